// `wtcheck replay CASE.json`: re-evaluate a saved case with the oracle and kernels.
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "judge/judge.h"
#include "cli/commands.h"
#include "cli/options.h"
#include "cli/scene_rebuild.h"
#include "io/input_error.h"
#include "scene/effects.h"
#include "io/case_io.h"
#include "oracle/oracle.h"
#include "bvh/traversal.h"
#include "scene/ray_oracle.h"

namespace wtcheck::cli {
namespace {

std::string vec_text(const Vec3f& v) { return fmt::format("({}, {}, {})", hex_float(v[0]), hex_float(v[1]), hex_float(v[2])); }

struct ReplayOptions {
  std::string file, kernels = "all";
  bool json = false;
};

std::string vec(const Vec3f& v) {
  return fmt::format("({}, {}, {})", hex_float(v[0]), hex_float(v[1]), hex_float(v[2]));
}

int run(const ReplayOptions& o) {
  const auto kernels = parse_kernels("--kernels", o.kernels);
  const Case c = load_case(o.file);
  oracle::Stats stats;
  CaseFacts facts;
  facts.establish(c, stats);
  const std::span<const oracle::PairResult> verdicts = facts.oracle();
  std::vector<std::optional<std::string>> t_exact;
  for (const Triangle& t : c.triangles) t_exact.push_back(oracle::exact_plane_t(c.ray, t));

  nlohmann::json j;
  j["file"] = o.file;
  j["topology"] = std::string(to_string(c.topology));
  j["triangles"] = nlohmann::json::array();
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const auto& r = verdicts[i];
    j["triangles"].push_back(
        {{"oracle", std::string(oracle::to_string(r.category))},
         {"in_band", r.in_band},
         {"in_band_cull", r.in_band_cull},
         {"facing", r.facing},
         {"facing_robust", r.facing_robust},
         {"edge_sign", {r.edge_sign[0], r.edge_sign[1], r.edge_sign[2]}},
         {"edge_robust", {to_int(r.edge_robust[0]), to_int(r.edge_robust[1]), to_int(r.edge_robust[2])}},
         {"range_robust", r.range_robust},
         {"t_exact", t_exact[i] ? nlohmann::json(*t_exact[i]) : nlohmann::json(nullptr)},
         {"t_exact_float", oracle::is_hit(r.category) ? nlohmann::json(hex_float(r.t)) : nlohmann::json(nullptr)}});
  }
  j["kernels"] = nlohmann::json::object();
  j["verdicts"] = nlohmann::json::object();
  Judge judge;
  for (const KernelInfo* k : kernels) {
    std::vector<std::optional<KernelHit>> hits;
    const FailureMask failed = judge.run(*k, c, facts, &hits).failures;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& h : hits)
      list.push_back({{"hit", h.has_value()}, {"t", h ? nlohmann::json(hex_float(h->t)) : nlohmann::json(nullptr)}});
    j["kernels"][std::string(k->name)] = list;
    nlohmann::json v = nlohmann::json::array();
    for (int i = 0; i < kFailureKinds; ++i)
      if ((failed >> i) & 1u) v.push_back(failure_kind_name(i));
    j["verdicts"][std::string(k->name)] = v;
  }
  // A case cut from a scene also replays the traversal over its saved leaves.
  const auto kind = c.scene ? traversal_from_string(c.scene->traversal) : std::nullopt;
  std::optional<EffectKind> effect;
  if (c.scene) {
    effect = effect_from_string(c.scene->effect);
    if (!effect) throw InputError(o.file, "scene.effect", "unknown effect " + quote_input(c.scene->effect));
  }
  // A hit_parity case needs every hit on the whole scene (its side comes from the whole
  // mesh), a secondary_visibility case its primary ray first: they replay there only.
  const bool leaf_replay = kind && *effect != EffectKind::hit_parity && *effect != EffectKind::secondary_visibility;
  if (leaf_replay) {
    RayAnalysis a;  // the oracle over the case's triangles, as the scene effect judged it
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
      a.triangles.push_back(std::uint32_t(i));
      a.results.push_back(verdicts[i]);
      if (oracle::is_hit(verdicts[i].category) && (!a.closest_t || verdicts[i].t < *a.closest_t)) a.closest_t = verdicts[i].t;
    }
    Aabb bounds;
    bounds.lo = c.scene->bounds_lo;
    bounds.hi = c.scene->bounds_hi;
    nlohmann::json st = {{"traversal", c.scene->traversal}, {"leaves", c.scene->leaves.size()},
                         {"finding", c.scene->finding}, {"kernels", nlohmann::json::object()}};
    for (const KernelInfo* k : kernels) {
      KernelStats ks;
      TraversalStats ts;
      const auto h = trace_leaves(c.scene->leaves, c.triangles, bounds, c.ray, *k->impl, *kind, ks, ts);
      // Does this kernel, through the saved leaves, fail the way the scene run recorded?
      const char* finding = judge_ray(*effect, &a, h ? std::optional(h->triangle) : std::nullopt, k->culls_backfaces);
      const bool fails = finding && c.scene->finding == finding;
      st["kernels"][std::string(k->name)] = {{"hit", h.has_value()},
                                             {"triangle", h ? nlohmann::json(h->triangle) : nlohmann::json(nullptr)},
                                             {"t", h ? nlohmann::json(hex_float(h->hit.t)) : nlohmann::json(nullptr)},
                                             {"fails_as_recorded", fails}};
    }
    j["scene_trace"] = st;
  }
  // Every scene case also replays on its whole scene, through the tracer that failed.
  std::optional<RebuiltTrace> whole;
  if (c.scene) {
    whole = replay_on_whole_scene(c, o.file);
    j["whole_scene"] = to_json(*whole);
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("case {}: {} triangle(s), topology {}\n", o.file, c.triangles.size(), to_string(c.topology));
  fmt::print("ray org {} dir {} t in ({}, {})\n", vec(c.ray.org), vec(c.ray.dir), hex_float(c.ray.tnear),
             hex_float(c.ray.tfar));
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    const auto& t = j["triangles"][i];
    fmt::print("triangle {}: oracle {}, in band {}, t_exact {}{}\n", i, t["oracle"].get<std::string>(),
               verdicts[i].in_band ? "yes" : "no", t_exact[i].value_or("none"),
               oracle::is_hit(verdicts[i].category) ? " (" + hex_float(verdicts[i].t) + ")" : "");
  }
  for (const KernelInfo* k : kernels) {
    std::string line = fmt::format("{:<24}", k->name);
    for (const auto& h : j["kernels"][std::string(k->name)])
      line += h["hit"].get<bool>() ? fmt::format(" hit t={}", h["t"].get<std::string>()) : " miss";
    const auto& v = j["verdicts"][std::string(k->name)];
    line += v.empty() ? "  ok" : fmt::format("  {}", fmt::join(v.get<std::vector<std::string>>(), ", "));
    fmt::print("{}\n", line);
  }
  if (c.scene) {
    fmt::print("from scene {}: effect {}, {} with {} traversal, ray {}: {}\n", c.scene->scene, c.scene->effect,
               c.scene->kernel, c.scene->traversal, c.scene->ray_index, c.scene->finding);
    if (!kind) fmt::print("  ({} brings its own traversal: only the kernel tests above replay)\n", c.scene->traversal);
    if (c.scene->primary)
      fmt::print("  secondary ray spawned with {} ({}) from the hit of the primary ray org {} dir {}\n", c.scene->policy,
                 c.scene->direction, vec_text(c.scene->primary->org), vec_text(c.scene->primary->dir));
  }
  if (leaf_replay) {
    const auto& st = j["scene_trace"];
    fmt::print("through {} over the {} saved leaves:\n", c.scene->traversal, c.scene->leaves.size());
    for (const KernelInfo* k : kernels) {
      const auto& r = st["kernels"][std::string(k->name)];
      fmt::print("{:<24} {}{}\n", k->name,
                 r["hit"].get<bool>() ? fmt::format("hit triangle {} t={}", r["triangle"].get<std::uint32_t>(), r["t"].get<std::string>())
                                      : std::string("miss"),
                 r["fails_as_recorded"].get<bool>() ? "  (" + c.scene->finding + ")" : "");
    }
  }
  if (whole) {
    if (!whole->rebuilt) {
      fmt::print("whole scene: not replayed: {}\n", whole->why);
    } else {
      fmt::print("whole scene rebuilt, {}+{}{}: {}{}\n", whole->kernel, whole->traversal,
                 whole->library.empty() ? "" : " (" + whole->library + ")",
                 whole->hits ? fmt::format("{} hits{}", *whole->hits, whole->invalid ? " (and invalid ones)" : "")
                 : whole->hit ? fmt::format("hit triangle {} t={}{}", whole->triangle, hex_float(whole->t),
                                            whole->invalid ? " (invalid)" : "")
                              : std::string("miss"),
                 whole->fails_as_recorded ? "  (" + c.scene->finding + ", as recorded)"
                 : whole->finding.empty() ? "  (correct now: the finding does not reproduce)"
                                          : "  (" + whole->finding + ", recorded " + c.scene->finding + ")");
    }
  }
  return 0;
}

}  // namespace

void add_replay_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<ReplayOptions>();
  auto* r = app.add_subcommand("replay", "re-evaluate a saved case file");
  r->add_option("case", opts->file, "case file (wtcheck-case/1)")->required();
  r->add_option("--kernels", opts->kernels, "comma-separated kernel names, or all")->capture_default_str();
  r->add_flag("--json", opts->json, "print the result as JSON");
  r->callback([opts, &action] { action = [opts] { return run(*opts); }; });
}

}  // namespace wtcheck::cli
