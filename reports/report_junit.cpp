#include "reports/report_junit.h"

#include "reports/claims_report.h"

#include <filesystem>

#include <fmt/format.h>

#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck {

using nlohmann::json;

namespace {

struct Case {
  std::string classname, name;
  enum class Kind { passed, failed, skipped } kind = Kind::passed;
  std::string message;  // failure or skip message
  std::string detail;   // failure body
};

struct Suite {
  std::string name;
  std::vector<std::pair<std::string, std::string>> properties;
  std::vector<Case> cases;
};

std::string render_suite(const Suite& s) {
  std::size_t failed = 0, skipped = 0;
  for (const Case& c : s.cases) {
    failed += c.kind == Case::Kind::failed;
    skipped += c.kind == Case::Kind::skipped;
  }
  std::string x = fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"{}\">\n",
                              xml_escape(s.name), s.cases.size(), failed, skipped);
  if (!s.properties.empty()) {
    x += "    <properties>\n";
    for (const auto& [k, v] : s.properties)
      x += fmt::format("      <property name=\"{}\" value=\"{}\"/>\n", xml_escape(k), xml_escape(v));
    x += "    </properties>\n";
  }
  for (const Case& c : s.cases) {
    x += fmt::format("    <testcase classname=\"{}\" name=\"{}\"", xml_escape(c.classname), xml_escape(c.name));
    if (c.kind == Case::Kind::passed) {
      x += "/>\n";
    } else if (c.kind == Case::Kind::skipped) {
      x += fmt::format(">\n      <skipped message=\"{}\"/>\n    </testcase>\n", xml_escape(c.message));
    } else {
      x += fmt::format(">\n      <failure type=\"gate\" message=\"{}\">{}</failure>\n    </testcase>\n",
                       xml_escape(c.message), xml_escape(c.detail));
    }
  }
  return x + "  </testsuite>\n";
}

std::vector<std::pair<std::string, std::string>> build_properties(const ReportDoc& d) {
  std::vector<std::pair<std::string, std::string>> p = {{"source", d.source}};
  if (d.json.contains("version")) p.emplace_back("version", d.json.at("version").get<std::string>());
  if (d.json.contains("seed")) p.emplace_back("seed", std::to_string(d.json.at("seed").get<std::uint64_t>()));
  if (d.json.contains("build")) {
    const json& b = d.json.at("build");
    for (const char* k : {"compiler", "build_type", "fp_flags", "flags"})
      p.emplace_back(std::string("build.") + k, b.at(k).get<std::string>());
  }
  return p;
}

Suite campaign_suite(const ReportDoc& d) {
  Suite s{"campaign " + d.source, build_properties(d), {}};
  const GateRule rule = gate_rule_of(d.json);
  const GatePremise premise = rule.premise;
  s.properties.emplace_back("gate.premise", to_string(premise));
  s.properties.emplace_back("gate.double_hits", rule.double_hits ? "true" : "false");
  const std::string note = premise_note(premise);
  const std::filesystem::path dir = std::filesystem::path(d.source).parent_path();
  for (const json& row : d.json.at("results")) {
    Case c;
    const std::string kernel = row.at("kernel").get<std::string>();
    c.classname = "campaign." + kernel;
    c.name = row.at("generator").get<std::string>();
    const GatedFailures g = row_gated_failures(row, rule);
    const std::uint64_t fn = g.false_negatives, cr = g.cracks, sh = g.single_hit_violations;
    const std::uint64_t pairs = row.at("pairs").get<std::uint64_t>();
    const std::uint64_t out = row.at("false_negatives_outside_premise").get<std::uint64_t>() +
                              row.at("cracks_outside_premise").get<std::uint64_t>();
    std::string counts = rule.double_hits
                             ? fmt::format("{} false negatives, {} cracks, {} single-hit violations in {} pairs", fn, cr, sh, pairs)
                             : fmt::format("{} false negatives, {} cracks in {} pairs", fn, cr, pairs);
    counts += note.empty() ? fmt::format(" ({} of them outside the paper's premise)", out)
                           : fmt::format(", {}; {} more outside it", note, out);
    if (!is_gated(d.json, kernel)) {
      c.kind = Case::Kind::skipped;
      c.message = "not gated: " + counts;
    } else if (g.total() > 0) {
      c.kind = Case::Kind::failed;
      c.message = counts;
      c.detail = fmt::format("{} on {}: {} ({} per million pairs); also {} false positives, {} double hits.\n",
                             kernel, c.name, counts, short_number(per_million(g.total(), pairs)),
                             row.at("false_positives").get<std::uint64_t>(), row.at("double_hits").get<std::uint64_t>());
      for (const json& f : d.json.at("failures"))
        if (f.at("kernel") == kernel && f.at("generator") == c.name &&
            (f.at("verdict") == "false_negative" || f.at("verdict") == "crack" ||
             (rule.double_hits && f.at("verdict") == "single_hit_violation")))
          c.detail += "saved (wtcheck replay): " + (dir / f.at("file").get<std::string>()).string() + "\n";
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

Suite scene_suite(const ReportDoc& d) {
  Suite s{"scene " + d.source, build_properties(d), {}};
  s.properties.emplace_back("scene", d.json.at("scene").get<std::string>());
  for (const SceneGate& g : scene_gates(d.json)) {
    Case c;
    c.classname = "scene." + g.name;
    c.name = d.json.at("scene").get<std::string>();
    if (g.leaks > 0) {
      c.kind = Case::Kind::failed;
      c.message = fmt::format("{} leaks in {} rays", g.leaks, g.rays);
      for (const std::string& e : g.effect_leaks) c.detail += e + "\n";
      c.detail += "saved rays (wtcheck replay): " +
                  (std::filesystem::path(d.source).parent_path() / "cases" / g.name).string() + "/";
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

Suite claims_suite(const ReportDoc& d) {
  Suite s{"claims " + d.source, build_properties(d), {}};
  for (const json& claim : d.json.at("claims")) {
    if (!claim.at("kernel_depends").get<bool>()) continue;
    Case c;
    c.classname = "claims";
    c.name = claim.at("id").get<std::string>();
    if (breaks_guarantee(claim)) {
      const bool own = claim.contains("guarantee") && claim.at("guarantee").is_object();
      const json& form = own ? claim.at("guarantee") : claim;
      c.kind = Case::Kind::failed;
      c.message = "refuted: " + form.at("result").get<std::string>();
      c.detail = form.at("claim").get<std::string>();
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

}  // namespace

std::string report_junit(const ReportInputs& in) {
  std::vector<Suite> suites;
  for (const ReportDoc& d : in.campaigns) suites.push_back(campaign_suite(d));
  for (const ReportDoc& d : in.scenes) suites.push_back(scene_suite(d));
  for (const ReportDoc& d : in.claims) suites.push_back(claims_suite(d));
  std::size_t tests = 0, failed = 0, skipped = 0;
  std::string body;
  for (const Suite& s : suites) {
    for (const Case& c : s.cases) {
      ++tests;
      failed += c.kind == Case::Kind::failed;
      skipped += c.kind == Case::Kind::skipped;
    }
    body += render_suite(s);
  }
  return fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<testsuites name=\"wtcheck\" tests=\"{}\" failures=\"{}\" errors=\"0\" skipped=\"{}\">\n{}"
                     "</testsuites>\n",
                     tests, failed, skipped, body);
}

}  // namespace wtcheck
