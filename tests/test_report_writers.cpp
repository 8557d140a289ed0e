// The files people read, from reports built in memory: junit.xml (a testcase per
// kernel x generator and gated kernel+traversal x scene, failures with counts, escaping,
// totals), the short report.md, report.html's notices for missing inputs, and the input
// checks that name the file and the field.
#include <gtest/gtest.h>

#include <string>

#include "io/input_error.h"
#include "reports/claims_parse.h"
#include "reports/report_brief.h"
#include "reports/report_html.h"
#include "reports/report_inputs.h"
#include "reports/report_junit.h"
#include "report_docs.h"
#include "xml_tree.h"

namespace {

using nlohmann::json;
using wtcheck::ReportInputs;
using wtcheck::testing::campaign_doc;
using wtcheck::testing::RowCounts;
using wtcheck::testing::XmlNode;

bool contains(const std::string& hay, const std::string& needle) { return hay.find(needle) != std::string::npos; }

ReportInputs campaign_inputs(const json& doc, const std::string& source = "run/report.json") {
  ReportInputs in;
  wtcheck::add_report_json(in, doc, source);
  return in;
}

const XmlNode* find_case(const XmlNode& root, const std::string& classname, const std::string& name) {
  for (const XmlNode* c : root.all("testcase"))
    if (c->attrs.at("classname") == classname && c->attrs.at("name") == name) return c;
  return nullptr;
}

// Every testsuite's and the root's tests/failures/skipped equal what their testcases say.
void expect_totals_consistent(const XmlNode& root) {
  std::size_t tests = 0, failures = 0, skipped = 0;
  for (const XmlNode* s : root.all("testsuite")) {
    std::size_t t = 0, f = 0, k = 0;
    for (const XmlNode& c : s->children) {
      if (c.name != "testcase") continue;
      ++t;
      f += c.child("failure") != nullptr;
      k += c.child("skipped") != nullptr;
    }
    EXPECT_EQ(s->attrs.at("tests"), std::to_string(t)) << s->attrs.at("name");
    EXPECT_EQ(s->attrs.at("failures"), std::to_string(f)) << s->attrs.at("name");
    EXPECT_EQ(s->attrs.at("skipped"), std::to_string(k)) << s->attrs.at("name");
    EXPECT_EQ(s->attrs.at("errors"), "0");
    tests += t;
    failures += f;
    skipped += k;
  }
  EXPECT_EQ(root.attrs.at("tests"), std::to_string(tests));
  EXPECT_EQ(root.attrs.at("failures"), std::to_string(failures));
  EXPECT_EQ(root.attrs.at("skipped"), std::to_string(skipped));
}

TEST(Junit, GatedRowWithFailuresFailsWithItsCountsAndACleanOneDoesNot) {
  const json doc = campaign_doc({"watertight", "moller_trumbore"}, {"fans", "random"}, {"watertight", "moller_trumbore"},
                                [](const std::string& k, const std::string& g) {
                                  RowCounts c;
                                  if (k == "moller_trumbore" && g == "fans") {
                                    c.false_negatives = 3;
                                    c.cracks = 4;
                                  }
                                  return c;
                                });
  const XmlNode root = wtcheck::testing::parse_xml(wtcheck::report_junit(campaign_inputs(doc)));
  EXPECT_EQ(root.name, "testsuites");
  ASSERT_EQ(root.all("testcase").size(), 4u);
  const XmlNode* bad = find_case(root, "campaign.moller_trumbore", "fans");
  ASSERT_NE(bad, nullptr);
  const XmlNode* failure = bad->child("failure");
  ASSERT_NE(failure, nullptr);
  EXPECT_TRUE(contains(failure->attrs.at("message"), "3 false negatives, 4 cracks in 1000 pairs"))
      << failure->attrs.at("message");
  for (const auto& [k, g] : {std::pair{"watertight", "fans"}, {"watertight", "random"}, {"moller_trumbore", "random"}}) {
    const XmlNode* ok = find_case(root, std::string("campaign.") + k, g);
    ASSERT_NE(ok, nullptr) << k << " " << g;
    EXPECT_EQ(ok->child("failure"), nullptr) << k << " " << g;
    EXPECT_EQ(ok->child("skipped"), nullptr) << k << " " << g;
  }
  expect_totals_consistent(root);
  EXPECT_EQ(root.attrs.at("failures"), "1");
}

TEST(Junit, UngatedRowsAreSkippedWithTheirCountsNotFailed) {
  const json doc = campaign_doc({"watertight", "plucker"}, {"large_offset"}, {"watertight"},
                                [](const std::string& k, const std::string&) {
                                  RowCounts c;
                                  if (k == "plucker") c.cracks = 60;
                                  return c;
                                });
  const XmlNode root = wtcheck::testing::parse_xml(wtcheck::report_junit(campaign_inputs(doc)));
  const XmlNode* p = find_case(root, "campaign.plucker", "large_offset");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->child("failure"), nullptr);
  ASSERT_NE(p->child("skipped"), nullptr);
  EXPECT_TRUE(contains(p->child("skipped")->attrs.at("message"), "60 cracks"));
  expect_totals_consistent(root);
  EXPECT_EQ(root.attrs.at("failures"), "0");
  EXPECT_EQ(root.attrs.at("skipped"), "1");
}

TEST(Junit, NamesAreEscapedAndTheXmlIsWellFormed) {
  const std::string kernel = "k<&>\"'\x01";
  const std::string generator = "g & <gen>";
  const json doc = campaign_doc({kernel}, {generator}, {kernel}, [](const std::string&, const std::string&) {
    RowCounts c;
    c.cracks = 1;
    return c;
  });
  const std::string xml = wtcheck::report_junit(campaign_inputs(doc, "dir <&>/report.json"));
  EXPECT_FALSE(contains(xml, "k<&")) << xml;
  const XmlNode root = wtcheck::testing::parse_xml(xml);  // throws when not well-formed
  // The control character (not allowed in XML 1.0) is replaced; everything else survives.
  const XmlNode* c = find_case(root, "campaign.k<&>\"'?", generator);
  ASSERT_NE(c, nullptr) << xml;
  EXPECT_NE(c->child("failure"), nullptr);
  EXPECT_EQ(root.all("testsuite").at(0)->attrs.at("name"), "campaign dir <&>/report.json");
  expect_totals_consistent(root);
}

// A gated kernel whose only failures lie outside the paper's premise fails the default gate
// and passes `--premise paper`, and every file the gate is read from says which it was.
TEST(Junit, PaperPremiseGateIgnoresFailuresOutsideThePremiseAndSaysSo) {
  const auto counts = [](const std::string&, const std::string& g) {
    RowCounts c;
    if (g == "subnormal") {
      c.pairs_outside_premise = c.pairs;
      c.false_negatives = c.false_negatives_outside_premise = 5;
      c.cracks = c.cracks_outside_premise = 2;
    }
    return c;
  };
  for (const char* premise : {"all", "paper"}) {
    SCOPED_TRACE(premise);
    const bool paper = std::string(premise) == "paper";
    const json doc = campaign_doc({"watertight"}, {"random", "subnormal"}, {"watertight"}, counts, premise);
    const ReportInputs in = campaign_inputs(doc);
    const XmlNode root = wtcheck::testing::parse_xml(wtcheck::report_junit(in));
    const XmlNode* sub = find_case(root, "campaign.watertight", "subnormal");
    ASSERT_NE(sub, nullptr);
    EXPECT_EQ(sub->child("failure") == nullptr, paper);
    EXPECT_EQ(root.attrs.at("failures"), paper ? "0" : "1");
    const std::string xml = wtcheck::report_junit(in);
    EXPECT_TRUE(contains(xml, std::string("name=\"gate.premise\" value=\"") + premise + "\"")) << xml;
    const std::string md = wtcheck::report_brief_markdown(in, "`report.html`");
    EXPECT_EQ(md.rfind(paper ? "## wtcheck: gate PASSED" : "## wtcheck: gate FAILED", 0), 0u) << md;
    EXPECT_EQ(contains(md, "inside the paper's premise only"), paper) << md;
    EXPECT_EQ(contains(wtcheck::report_html(in), "inside the paper&#39;s premise only") ||
                  contains(wtcheck::report_html(in), "inside the paper's premise only"),
              paper);
    expect_totals_consistent(root);
  }
}

TEST(Junit, SceneReportsGiveOneCasePerGatedPairAndFailOnLeaks) {
  ReportInputs in;
  wtcheck::add_report_json(in,
                           wtcheck::testing::scene_doc("Shifted40k",
                                                       {{"watertight", "conservative", "interior_visibility", 1000, 0},
                                                        {"watertight", "conservative", "grazing_visibility", 500, 0},
                                                        {"plucker", "standard", "interior_visibility", 1000, 7},
                                                        {"embree", "embree", "interior_visibility", 1000, 2}},
                                                       {"watertight+conservative", "embree+embree"}),
                           "s/report.json");
  const XmlNode root = wtcheck::testing::parse_xml(wtcheck::report_junit(in));
  ASSERT_EQ(root.all("testcase").size(), 2u);  // ungated plucker+standard is not a testcase
  const XmlNode* wt = find_case(root, "scene.watertight+conservative", "Shifted40k");
  ASSERT_NE(wt, nullptr);
  EXPECT_EQ(wt->child("failure"), nullptr);
  const XmlNode* em = find_case(root, "scene.embree+embree", "Shifted40k");
  ASSERT_NE(em, nullptr);
  ASSERT_NE(em->child("failure"), nullptr);
  EXPECT_TRUE(contains(em->child("failure")->attrs.at("message"), "2 leaks in 1000 rays"));
  expect_totals_consistent(root);
}

TEST(Junit, RefutedClaimsTheKernelDependsOnFail) {
  ReportInputs in;
  in.claims.push_back({"c/claims.json", wtcheck::testing::claims_ledger({{"sign_conservative", "holds"},
                                                                      {"fallback_exact", "refuted"}}, true)});
  in.claims.push_back({"d/claims.json", wtcheck::testing::claims_ledger({{"shear_range", "refuted"}}, false)});
  const XmlNode root = wtcheck::testing::parse_xml(wtcheck::report_junit(in));
  ASSERT_EQ(root.all("testcase").size(), 2u);  // claims the kernel does not depend on are no testcases
  ASSERT_NE(find_case(root, "claims", "fallback_exact"), nullptr);
  EXPECT_NE(find_case(root, "claims", "fallback_exact")->child("failure"), nullptr);
  EXPECT_EQ(find_case(root, "claims", "sign_conservative")->child("failure"), nullptr);
  expect_totals_consistent(root);
}

TEST(ReportMarkdown, IsShortWithEighteenKernelsAndTwelveGenerators) {
  std::vector<std::string> kernels, generators;
  for (int i = 0; i < 18; ++i) kernels.push_back("moller_trumbore_double@fastmath_" + std::to_string(i));
  for (int i = 0; i < 12; ++i) generators.push_back("generator_" + std::to_string(i));
  const json doc = campaign_doc(kernels, generators, {kernels[0], kernels[1]}, [](const std::string& k, const std::string&) {
    RowCounts c;
    c.pairs = 2'500'000;
    c.cracks = k.back() == '1' ? 123456 : 0;
    return c;
  });
  const std::string md = wtcheck::report_brief_markdown(campaign_inputs(doc), "`report.html`");
  EXPECT_LT(md.size(), 4096u) << md;
  // The verdict comes first and names the failing gated kernel with its counts.
  EXPECT_EQ(md.rfind("## wtcheck: gate FAILED", 0), 0u) << md;
  EXPECT_TRUE(contains(md, kernels[1] + " in run/report.json: 0 false negatives + 1,481,472 cracks")) << md;
  EXPECT_TRUE(contains(md, "`report.html`"));
}

TEST(ReportHtml, SaysWhichInputIsMissingAndWhichCommandWritesIt) {
  const json doc = campaign_doc({"watertight"}, {"fans"}, {}, [](const std::string&, const std::string&) {
    return RowCounts{};
  });
  const std::string html = wtcheck::report_html(campaign_inputs(doc));
  EXPECT_TRUE(contains(html, "wtcheck paper-table --out DIR"));
  EXPECT_TRUE(contains(html, "wtcheck verify --out DIR"));
  EXPECT_FALSE(contains(html, "<script"));
  ReportInputs claims_only;
  claims_only.claims.push_back({"c/claims.json", wtcheck::testing::claims_ledger({{"a", "holds"}}, true)});
  const std::string h2 = wtcheck::report_html(claims_only);
  EXPECT_TRUE(contains(h2, "wtcheck campaign --out DIR"));
  EXPECT_FALSE(contains(h2, "id=\"failures-chart-0\""));
}

TEST(ReportInputs, BadDocumentsNameTheFileAndTheField) {
  json doc = campaign_doc({"watertight"}, {"fans"}, {}, [](const std::string&, const std::string&) { return RowCounts{}; });
  auto message = [](const json& j) {
    try {
      ReportInputs in;
      wtcheck::add_report_json(in, j, "x/report.json");
    } catch (const wtcheck::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json a = doc;
  a["results"][0].erase("cracks");
  EXPECT_TRUE(contains(message(a), "x/report.json: field 'results[0].cracks': missing")) << message(a);
  json b = doc;
  b["format"] = "wtcheck-report/2";
  EXPECT_TRUE(contains(message(b), "field 'format'")) << message(b);
  json c = doc;
  c["gate"]["kernels"] = json::array({1});
  EXPECT_TRUE(contains(message(c), "field 'gate.kernels[0]'")) << message(c);
  json d = doc;
  d["results"][0]["pairs"] = -1;
  EXPECT_TRUE(contains(message(d), "field 'results[0].pairs'")) << message(d);
  EXPECT_EQ(message(doc), "no error");
}

TEST(ReportInputs, LedgersFromBeforeTheGuaranteeFormStillReadAndABadOneIsRefused) {
  json doc = wtcheck::testing::claims_doc({{"sign_conservative", "refuted"}}, true);
  doc["claims"][0].erase("guarantee");  // as written before claims had a guarantee form
  const wtcheck::Ledger l = wtcheck::ledger_from_json(doc, "old/claims.json");
  ASSERT_EQ(l.claims.size(), 1u);
  EXPECT_FALSE(l.claims[0].guarantee.has_value());
  EXPECT_TRUE(wtcheck::breaks_guarantee(l.claims[0]));  // the claim itself is what the guarantee needs
  doc["claims"][0]["guarantee"] = 3;
  try {
    (void)wtcheck::ledger_from_json(doc, "bad/claims.json");
    ADD_FAILURE() << "a guarantee that is a number was accepted";
  } catch (const wtcheck::InputError& e) {
    EXPECT_TRUE(contains(e.what(), "bad/claims.json")) << e.what();
    EXPECT_TRUE(contains(e.what(), "'claims[0].guarantee'")) << e.what();
  }
}

}  // namespace
