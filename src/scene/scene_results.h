// What a scene campaign computed: plain data for the report writers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/build_meta.h"

namespace wtcheck {

// A failing ray saved as a case file (the lowest ray indices are saved).
struct SavedRay {
  std::uint64_t ray_index = 0;
  std::string finding;
  std::string file;  // relative to the report's folder
  bool operator==(const SavedRay&) const = default;
};

struct SceneRow {
  std::string kernel, traversal, scene, effect;
  std::uint64_t rays = 0;
  // Rays that must hit and hit nothing: every ray of interior_visibility and
  // exact_closest_hit (closed mesh, interior origin); grazing rays with a robust hit.
  std::uint64_t leaks = 0;
  // exact_closest_hit (`judged_closest`): hits on a robust miss, or behind a robust hit
  // beyond both t enclosures; the t error of acceptable hits in float ulps.
  bool judged_closest = false;
  std::uint64_t wrong_closest = 0;
  std::uint64_t t_error_max_ulps = 0, t_error_count = 0;
  double t_error_sum_ulps = 0.0;
  // grazing_visibility (`judged_grazing`): rays with a robust hit / all robust misses,
  // and hits on rays that must miss.
  bool judged_grazing = false;
  std::uint64_t must_hit = 0, must_miss = 0, false_hits = 0;
  // hit_parity (`judged_parity`: the tracer lists every hit and does not cull): rays whose
  // point's side was decided, and of them those whose hit count has the wrong parity, more
  // hits than exact crossings, fewer (the last two where the ray is in general position).
  bool judged_parity = false;
  std::uint64_t parity_judged = 0, parity_errors = 0, extra_hits = 0, missing_hits = 0;
  // secondary_visibility (`judged_secondary`), one row per tracer, policy and direction:
  // secondary rays judged (their primary hit lies on its closed triangle and the direction
  // leaves the plane), hits on the surface at the spawn point, first hits of the exact line
  // that the spawned ray cannot reach (skipped) or reaches and the tracer misses, hits where
  // the line meets nothing, origins on the wrong side of the plane, and hits the policy
  // could not spawn from (normal_bound where the kernel claims no bound).
  bool judged_secondary = false;
  std::string policy, direction;
  std::uint64_t secondary_rays = 0, self_hits = 0, skipped_hits = 0, missed_hits = 0, origins_inside = 0,
                unspawned = 0;
  // Answers that cannot be a hit (a triangle index out of range, a NaN t, a t outside
  // (tnear, tfar)): counted here and judged as misses, never trusted.
  std::uint64_t invalid_hits = 0;
  std::string library;  // what a tracer wraps and its version ("" for our own)
  std::uint64_t saved_cases = 0;
  std::vector<SavedRay> saved;
  std::uint64_t max_saved = 0;
  std::uint64_t box_tests = 0, triangle_tests = 0, fallbacks = 0;
  double seconds = 0.0;  // time in traversal and kernel, summed over threads
  bool counted = true;   // box_tests and triangle_tests are measured
  double rays_per_second() const { return seconds > 0 ? double(rays) / seconds : 0.0; }
  // Adds another part's counts and times (threads, shards); t_error_max_ulps is a maximum,
  // t_error_sum_ulps a sum of integers below 2^53, exact in any order. `saved` is not merged.
  void add_counts(const SceneRow& o) {
    rays += o.rays;
    leaks += o.leaks;
    wrong_closest += o.wrong_closest;
    t_error_max_ulps = t_error_max_ulps > o.t_error_max_ulps ? t_error_max_ulps : o.t_error_max_ulps;
    t_error_sum_ulps += o.t_error_sum_ulps;
    t_error_count += o.t_error_count;
    must_hit += o.must_hit;
    must_miss += o.must_miss;
    false_hits += o.false_hits;
    parity_judged += o.parity_judged;
    parity_errors += o.parity_errors;
    extra_hits += o.extra_hits;
    missing_hits += o.missing_hits;
    secondary_rays += o.secondary_rays;
    self_hits += o.self_hits;
    skipped_hits += o.skipped_hits;
    missed_hits += o.missed_hits;
    origins_inside += o.origins_inside;
    unspawned += o.unspawned;
    invalid_hits += o.invalid_hits;
    box_tests += o.box_tests;
    triangle_tests += o.triangle_tests;
    fallbacks += o.fallbacks;
    seconds += o.seconds;
  }
};

// A row's "kernel+traversal", the name a gate lists.
inline std::string tracer_name(const SceneRow& row) { return row.kernel + "+" + row.traversal; }

struct SceneResult {
  std::string scene;  // a description: mesh, triangle count, shift
  std::string scene_file;  // the wtcheck-scene/1 file, when run from one
  std::uint64_t triangles = 0;
  std::uint64_t seed = 0;
  unsigned threads = 1;
  double build_seconds = 0.0, wall_seconds = 0.0;
  std::vector<SceneRow> rows;
  std::uint64_t oracle_pairs = 0, oracle_exact_path = 0;
  // BVH memory: nodes and the leaf-order index map are beyond the mesh; the triangles
  // stored in leaf order are the mesh itself (the traversal reads no other copy).
  std::uint64_t bvh_node_bytes = 0, bvh_index_bytes = 0, bvh_triangle_bytes = 0;
  std::vector<std::string> gate, gate_failed;  // "kernel+traversal"
  // Why the run stopped before every effect was judged (a tracer that failed); "" when it
  // ran to the end. The rows then hold what was judged before.
  std::string interrupted;
  std::uint64_t shard_index = 0, shard_count = 1;  // `--shard I/N`: each effect's rays sliced
  BuildMeta build;
};

// The scene gate rule: a gated kernel+traversal fails when any of its rows has a leak.
// Returns the gated names of `r` that fail, in the gate's order.
inline std::vector<std::string> failed_scene_gates(const SceneResult& r) {
  std::vector<std::string> out;
  for (const std::string& g : r.gate) {
    bool failed = false;
    for (const SceneRow& row : r.rows) failed = failed || (tracer_name(row) == g && row.leaks > 0);
    if (failed) out.push_back(g);
  }
  return out;
}

}  // namespace wtcheck
