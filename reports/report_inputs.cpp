#include "reports/report_inputs.h"

#include <string_view>

#include "io/input_error.h"
#include "io/json_file.h"
#include "reports/claims_report.h"
#include "reports/peers_report.h"
#include "reports/report_json.h"
#include "reports/scene_report.h"

namespace wtcheck {

using nlohmann::json;

namespace {

// Field-by-field checks of one document; every message names the file and the field.
class Checker {
 public:
  explicit Checker(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const { throw InputError(source_, path, what); }

  static std::string join(const std::string& path, std::string_view key) {
    std::string p = path;
    if (!p.empty()) p += '.';
    p.append(key);
    return p;
  }
  static std::string item(const std::string& path, std::size_t i) {
    std::string p = path;
    p.append("[").append(std::to_string(i)).append("]");
    return p;
  }

  const json& field(const json& j, const char* key, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(join(path, key), "missing");
    return *it;
  }
  const json& object(const json& j, const char* key, const std::string& path) const {
    const json& v = field(j, key, path);
    if (!v.is_object()) fail(join(path, key), "expected an object");
    return v;
  }
  const json& array(const json& j, const char* key, const std::string& path) const {
    const json& v = field(j, key, path);
    if (!v.is_array()) fail(join(path, key), "expected an array");
    return v;
  }
  void string(const json& j, const char* key, const std::string& path) const {
    if (!field(j, key, path).is_string()) fail(join(path, key), "expected a string");
  }
  // Counts are summed over rows, files and shards: each is at most 2^53 (exact in a
  // double), so no sum of them wraps around; a seed may be any 64-bit value.
  static constexpr std::uint64_t kMaxCount = std::uint64_t(1) << 53;
  void count(const json& j, const char* key, const std::string& path) const {
    const json& v = field(j, key, path);
    if (!is_count(v)) fail(join(path, key), "expected a non-negative integer");
    if (v.get<std::uint64_t>() > kMaxCount) fail(join(path, key), too_large(v));
  }
  void seed(const json& j, const char* key, const std::string& path) const {
    if (!is_count(field(j, key, path))) fail(join(path, key), "expected a non-negative integer");
  }
  void count_or_null(const json& j, const char* key, const std::string& path) const {
    const json& v = field(j, key, path);
    if (!v.is_null() && !is_count(v)) fail(join(path, key), "expected a non-negative integer or null");
    if (!v.is_null() && v.get<std::uint64_t>() > kMaxCount) fail(join(path, key), too_large(v));
  }
  static std::string too_large(const json& v) {
    return v.dump() + " is too large (at most 2^53 = " + std::to_string(kMaxCount) + ")";
  }
  void number(const json& j, const char* key, const std::string& path) const {
    const json& v = field(j, key, path);
    if (!v.is_number() || !(v.get<double>() >= 0)) fail(join(path, key), "expected a non-negative number");
  }
  void finite(const json& j, const char* key, const std::string& path) const {
    const json& v = field(j, key, path);
    if (!v.is_number()) fail(join(path, key), "expected a number");
  }
  void boolean(const json& j, const char* key, const std::string& path) const {
    if (!field(j, key, path).is_boolean()) fail(join(path, key), "expected true or false");
  }
  void strings(const json& j, const char* key, const std::string& path) const {
    const json& a = array(j, key, path);
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!a[i].is_string()) fail(item(join(path, key), i), "expected a string");
  }
  void format(const json& j, const char* expected) const {
    if (!j.is_object()) fail("", "expected a JSON object");
    const json& f = field(j, "format", "");
    if (!f.is_string() || f.get<std::string>() != expected)
      fail("format", "expected \"" + std::string(expected) + "\", got " + json_brief(f));
  }
  void build(const json& j) const {
    const json& b = object(j, "build", "");
    for (const char* k : {"compiler", "flags", "fp_flags", "build_type"}) string(b, k, "build");
  }
  // An optional key that is a string or null.
  void string_or_null(const json& j, const char* key, const std::string& path) const {
    if (j.contains(key) && !j.at(key).is_null()) string(j, key, path);
  }
  // One row of a scene report's or a peer table's results.
  void scene_row(const json& row, const std::string& p) const {
    for (const char* k : {"kernel", "traversal", "effect"}) string(row, k, p);
    count(row, "rays", p);
    count(row, "leaks", p);
    count_or_null(row, "wrong_closest", p);
    count_or_null(row, "false_hits", p);
    count(row, "invalid_hits", p);
    number(row, "rays_per_second", p);
    // A secondary_visibility row (a string "policy"; null or absent elsewhere, as in files
    // written before the effect existed) has its direction, scene and counts.
    if (row.contains("policy")) string_or_null(row, "policy", p);
    if (is_secondary_row(row)) {
      for (const char* k : {"direction", "scene"}) string(row, k, p);
      for (const char* k : {"secondary_rays", "self_hits", "skipped_hits", "missed_hits", "false_hits", "origins_inside",
                            "unspawned"})
        count(row, k, p);
    }
  }
  // Every element of j[key] must be an object; `each` checks one (with its path).
  template <class Each>
  void rows(const json& j, const char* key, const std::string& path, Each each) const {
    const json& a = array(j, key, path);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = item(join(path, key), i);
      if (!a[i].is_object()) fail(p, "expected an object");
      each(a[i], p);
    }
  }

 private:
  const std::string& source_;
};

}  // namespace

void ReportInputs::append(ReportInputs&& other) {
  for (auto [to, from] : {std::pair{&campaigns, &other.campaigns}, {&scenes, &other.scenes},
                          {&paper_tables, &other.paper_tables}, {&claims, &other.claims},
                           {&peers, &other.peers}})
    for (ReportDoc& d : *from) to->push_back(std::move(d));
}

void check_campaign_report(const json& j, const std::string& source) {
  const Checker c(source);
  c.format(j, kReportFormat);
  c.string(j, "version", "");
  c.seed(j, "seed", "");
  c.count(j, "cases_per_generator", "");
  c.number(j, "wall_seconds", "");
  c.build(j);
  c.rows(j, "results", "", [&](const json& row, const std::string& p) {
    c.string(row, "kernel", p);
    c.string(row, "generator", p);
    for (const char* k : {"pairs", "false_negatives", "false_positives", "cracks", "double_hits"}) c.count(row, k, p);
    // Of each count, the part outside the paper's premise: a count, and no larger than it.
    for (const auto& [part, whole] : {std::pair{"pairs_outside_premise", "pairs"},
                                      {"false_negatives_outside_premise", "false_negatives"},
                                      {"false_positives_outside_premise", "false_positives"},
                                      {"cracks_outside_premise", "cracks"}}) {
      c.count(row, part, p);
      if (row.at(part).get<std::uint64_t>() > row.at(whole).get<std::uint64_t>())
        c.fail(Checker::join(p, part), std::string("is larger than ") + whole);
    }
    c.number(row, "ns_per_pair", p);
  });
  c.rows(j, "failures", "", [&](const json& f, const std::string& p) {
    for (const char* k : {"kernel", "verdict", "generator", "file"}) c.string(f, k, p);
  });
  const json& gate = c.object(j, "gate", "");
  c.strings(gate, "kernels", "gate");
  c.string(gate, "premise", "gate");
  if (!gate_premise_from(gate.at("premise").get<std::string>()))
    c.fail("gate.premise", "expected \"all\" or \"paper\", got " + json_brief(gate.at("premise")));
}

void check_scene_report(const json& j, const std::string& source) {
  const Checker c(source);
  c.format(j, kSceneReportFormat);
  c.string(j, "version", "");
  c.seed(j, "seed", "");
  c.string(j, "scene", "");
  c.count(j, "triangles", "");
  c.build(j);
  c.rows(j, "results", "", [&](const json& row, const std::string& p) { c.scene_row(row, p); });
  c.strings(c.object(j, "gate", ""), "kernels", "gate");
  c.string_or_null(j, "interrupted", "");
}

void check_paper_table(const json& j, const std::string& source) {
  const Checker c(source);
  c.format(j, kPaperTableFormat);
  c.count(j, "rays_per_cell", "");
  c.seed(j, "seed", "");
  if (j.contains("build")) c.build(j);  // files written before it was recorded lack it
  c.rows(j, "cells", "", [&](const json& cell, const std::string& p) {
    c.string(cell, "cell", p);
    c.count(cell, "triangles", p);
    c.finite(cell, "shift", p);
    c.rows(cell, "rows", p, [&](const json& row, const std::string& rp) {
      c.string(row, "kernel", rp);
      c.string(row, "traversal", rp);
      c.count(row, "rays", rp);
      c.count(row, "leaks", rp);
      c.number(row, "rays_per_second", rp);
      if (row.contains("paper")) c.string(row, "paper", rp);
    });
  });
}

void check_claims(const json& j, const std::string& source) {
  const Checker c(source);
  c.format(j, kClaimsFormat);
  c.string(j, "version", "");
  c.seed(j, "seed", "");
  c.count(j, "cases_per_generator", "");
  c.build(j);
  c.rows(j, "claims", "", [&](const json& claim, const std::string& p) {
    for (const char* k : {"id", "section", "claim", "status", "result"}) c.string(claim, k, p);
    const std::string status = claim["status"].get<std::string>();
    if (status != "proved" && status != "holds" && status != "refuted" && status != "measured")
      c.fail(Checker::join(p, "status"), "expected proved, holds, refuted or measured, got " + quote_input(status));
    c.boolean(claim, "kernel_depends", p);
    if (claim.contains("guarantee") && !claim.at("guarantee").is_null()) {
      const std::string gp = Checker::join(p, "guarantee");
      const json& g = c.object(claim, "guarantee", p);
      for (const char* k : {"claim", "status", "result"}) c.string(g, k, gp);
      const std::string gs = g.at("status").get<std::string>();
      if (gs != "proved" && gs != "holds" && gs != "refuted")
        c.fail(Checker::join(gp, "status"), "expected proved, holds or refuted, got " + quote_input(gs));
    }
  });
  c.strings(j, "disagreements", "");
}

void check_peers(const json& j, const std::string& source) {
  const Checker c(source);
  c.format(j, kPeersFormat);
  c.string(j, "version", "");
  c.seed(j, "seed", "");
  c.count(j, "rays", "");
  c.build(j);
  c.strings(j, "scenes", "");
  c.rows(j, "results", "", [&](const json& row, const std::string& p) {
    c.scene_row(row, p);
    for (const char* k : {"scene", "library", "version"}) c.string(row, k, p);
  });
  c.string_or_null(j, "interrupted", "");
}

void add_report_json(ReportInputs& in, json j, const std::string& source) {
  const Checker c(source);
  if (!j.is_object()) c.fail("", "expected a JSON object");
  const json& f = c.field(j, "format", "");
  if (f == kReportFormat) {
    check_campaign_report(j, source);
    in.campaigns.push_back({source, std::move(j)});
  } else if (f == kSceneReportFormat) {
    check_scene_report(j, source);
    in.scenes.push_back({source, std::move(j)});
  } else {
    c.fail("format", "expected \"" + std::string(kReportFormat) + "\" or \"" + kSceneReportFormat + "\", got " + json_brief(f));
  }
}

ReportInputs load_report_dir(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!fs::exists(dir)) throw InputError(dir.string(), "", "no such folder");
  if (!fs::is_directory(dir)) throw InputError(dir.string(), "", "not a folder");
  ReportInputs in;
  bool any = false;
  if (const fs::path p = dir / "report.json"; fs::exists(p)) {
    add_report_json(in, read_json_file(p), p.string());
    any = true;
  }
  if (const fs::path p = dir / "paper-table.json"; fs::exists(p)) {
    json j = read_json_file(p);
    check_paper_table(j, p.string());
    in.paper_tables.push_back({p.string(), std::move(j)});
    any = true;
  }
  if (const fs::path p = dir / "claims.json"; fs::exists(p)) {
    json j = read_json_file(p);
    check_claims(j, p.string());
    in.claims.push_back({p.string(), std::move(j)});
    any = true;
  }
  if (const fs::path p = dir / "peers.json"; fs::exists(p)) {
    json j = read_json_file(p);
    check_peers(j, p.string());
    in.peers.push_back({p.string(), std::move(j)});
    any = true;
  }
  if (!any)
    throw InputError(dir.string(), "",
                     "holds none of report.json (wtcheck campaign or scene), paper-table.json (wtcheck paper-table), "
                     "claims.json (wtcheck verify) or peers.json (wtcheck peers)");
  return in;
}

}  // namespace wtcheck
