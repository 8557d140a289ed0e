#include "reports/report_junit.h"

#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "reports/report_summary.h"
#include "reports/text_format.h"

namespace wtcheck {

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

using Properties = std::vector<std::pair<std::string, std::string>>;

Properties build_properties(const std::string& source, std::uint64_t seed, const std::optional<BuildMeta>& build) {
  Properties p = {{"source", source}};
  if (build) p.emplace_back("version", build->version);
  p.emplace_back("seed", std::to_string(seed));
  if (build)
    for (const auto& [k, v] : {std::pair{"compiler", &build->compiler}, {"build_type", &build->build_type},
                               {"fp_flags", &build->fp_flags}, {"flags", &build->flags}})
      p.emplace_back(std::string("build.") + k, *v);
  return p;
}

// The saved failures of `kernel` on `generator` that the gate counts.
std::string saved_gated_failures(const CampaignResult& r, const std::filesystem::path& dir, const std::string& kernel,
                                 const std::string& generator) {
  std::string out;
  for (const FailureRecord& f : r.failures)
    if (f.kernel == kernel && f.generator == generator &&
        (f.verdict == "false_negative" || f.verdict == "crack" ||
         (r.gate_double_hits && f.verdict == "single_hit_violation")))
      out += "saved (wtcheck replay): " + (dir / f.file).string() + "\n";
  return out;
}

Suite campaign_suite(const ReportDoc<CampaignResult>& d) {
  const CampaignResult& r = d.data;
  Suite s{"campaign " + d.source, build_properties(d.source, r.seed, r.build), {}};
  const GateRule rule = r.gate_rule();
  s.properties.emplace_back("gate.premise", to_string(rule.premise));
  s.properties.emplace_back("gate.double_hits", rule.double_hits ? "true" : "false");
  const std::string note = premise_note(rule.premise);
  const std::filesystem::path dir = std::filesystem::path(d.source).parent_path();
  for (const ResultRow& row : r.rows) {
    Case c;
    c.classname = "campaign." + row.kernel;
    c.name = row.generator;
    const GatedFailures g = gated_failures(row.counts, rule);
    const std::uint64_t fn = g.false_negatives, cr = g.cracks, sh = g.single_hit_violations;
    const std::uint64_t pairs = row.counts.pairs;
    const std::uint64_t out = row.counts.false_negatives_outside_premise + row.counts.cracks_outside_premise;
    std::string counts = rule.double_hits
                             ? fmt::format("{} false negatives, {} cracks, {} single-hit violations in {} pairs", fn, cr, sh, pairs)
                             : fmt::format("{} false negatives, {} cracks in {} pairs", fn, cr, pairs);
    counts += note.empty() ? fmt::format(" ({} of them outside the paper's premise)", out)
                           : fmt::format(", {}; {} more outside it", note, out);
    if (!is_gated(r, row.kernel)) {
      c.kind = Case::Kind::skipped;
      c.message = "not gated: " + counts;
    } else if (g.total() > 0) {
      c.kind = Case::Kind::failed;
      c.message = counts;
      c.detail = fmt::format("{} on {}: {} ({} per million pairs); also {} false positives, {} double hits.\n",
                             row.kernel, c.name, counts, short_number(per_million(g.total(), pairs)),
                             row.counts.false_positives, row.counts.double_hits);
      c.detail += saved_gated_failures(r, dir, row.kernel, row.generator);
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

Suite scene_suite(const ReportDoc<SceneResult>& d) {
  Suite s{"scene " + d.source, build_properties(d.source, d.data.seed, d.data.build), {}};
  s.properties.emplace_back("scene", d.data.scene);
  for (const SceneGate& g : scene_gates(d.data)) {
    Case c;
    c.classname = "scene." + g.name;
    c.name = d.data.scene;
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

Suite claims_suite(const ReportDoc<Ledger>& d) {
  Suite s{"claims " + d.source, build_properties(d.source, d.data.seed, d.data.build), {}};
  for (const Claim& claim : d.data.claims) {
    if (!claim.kernel_depends) continue;
    Case c;
    c.classname = "claims";
    c.name = claim.id;
    if (breaks_guarantee(claim)) {
      c.kind = Case::Kind::failed;
      c.message = "refuted: " + (claim.guarantee ? claim.guarantee->result : claim.result);
      c.detail = claim.guarantee ? claim.guarantee->claim : claim.claim;
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

}  // namespace

std::string report_junit(const ReportInputs& in) {
  std::vector<Suite> suites;
  for (const auto& d : in.campaigns) suites.push_back(campaign_suite(d));
  for (const auto& d : in.scenes) suites.push_back(scene_suite(d));
  for (const auto& d : in.claims) suites.push_back(claims_suite(d));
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
