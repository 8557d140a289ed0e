#include "judge/verdicts.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/float_bits.h"

namespace wtcheck {

using oracle::Category;

std::string_view to_string(Verdict v) {
  constexpr std::string_view names[kVerdictCount] = {"false_negative", "false_positive", "crack",
                                                     "double_hit", "nonfinite_result", "single_hit_violation"};
  return names[int(v)];
}

namespace {

// Sign of the projected orientation (along the ray) of triangle i's apex against
// its edge k, with the edge taken from its lower to its higher vertex id. For the
// winding p -> q -> r this is sign(d . n) = -facing, negated when q < p.
int projected_side(const PatchTopology& topo, std::span<const oracle::PairResult> oracle,
                   std::size_t i, int k) {
  constexpr int kNext[3] = {1, 2, 0}, kAfterNext[3] = {2, 0, 1};
  const int p = topo.vertex_id[i][kNext[k]], q = topo.vertex_id[i][kAfterNext[k]];
  const int s = -oracle[i].facing;
  return s * (2 * int(p < q) - 1);  // without a branch: along a mesh's edges p < q looks random
}

// An edge is open (bounds the patch as the ray sees it) unless exactly two triangles
// share it and they project to opposite sides of it for every perturbation inside the
// band (both facings robust): a nearly edge-on neighbour may fold over in the
// kernel's view, making the edge a silhouette.
void open_edges(const PatchTopology& topo, std::span<const oracle::PairResult> oracle,
                std::vector<std::array<bool, 3>>& open) {
  open.assign(topo.edge_id.size(), {true, true, true});
  // Each edge used twice once, for both of its slots.
  for (std::size_t e = 0; e < topo.edge_use.size(); ++e) {
    if (topo.edge_use[e] != 2) continue;
    const auto [s0, s1] = topo.edge_slots[e];
    const std::size_t i = std::size_t(s0 / 3), j = std::size_t(s1 / 3);
    const int ki = s0 - 3 * int(i), kj = s1 - 3 * int(j);
    if (!oracle[i].facing_robust || !oracle[j].facing_robust) continue;
    const bool inner = projected_side(topo, oracle, i, ki) * projected_side(topo, oracle, j, kj) < 0;
    open[i][std::size_t(ki)] = open[j][std::size_t(kj)] = !inner;
  }
}

// The ray passes through the patch's covered region at a point robustly away from
// its open edges, at t robustly in range: every correct kernel must hit something.
// The boundary is the union of every triangle's open edges: a ray that may cross an
// open edge of any triangle near which it passes (an undecided open edge of a pair in
// band) is not required to hit.
bool must_hit(const CaseContext& ctx, const std::vector<std::array<bool, 3>>& open, bool cull) {
  const std::size_t n = ctx.triangles.size();
  for (std::size_t j = 0; j < n; ++j) {
    const oracle::PairResult& r = ctx.oracle[j];
    if (cull && r.facing <= 0) continue;
    if (!(cull ? r.in_band_cull : r.in_band)) continue;
    for (int k = 0; k < 3; ++k)
      if (open[j][k] && r.edge_robust[k] == oracle::RobustSign::undecided) return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const oracle::PairResult& r = ctx.oracle[i];
    if (!oracle::is_hit(r.category) || !r.range_robust) continue;
    if (cull && r.facing <= 0) continue;
    const int side = r.facing;  // the sign every edge function has on the inside
    bool robust = side != 0;
    for (int k = 0; k < 3 && robust; ++k)
      if (open[i][k] && !oracle::robustly(r.edge_robust[k], side)) robust = false;
    if (robust) return true;
  }
  return false;
}

// Where the ray exactly meets a feature shared by several triangles, how many of them
// the kernel reports. An inner edge is shared by two triangles that robustly project to
// opposite sides of it (an edge that is not open); every other shared edge is a
// silhouette (both on one side, a facing that may flip inside the band, or three or more
// triangles). An inner vertex is one whose every edge is inner; the others are boundary
// vertices. At an inner edge or vertex exactly one hit is right (docs/single_hit.md).
struct SharedFeatureHits {
  bool inner_edge_double = false, silhouette_double = false, inner_vertex_double = false,
       boundary_vertex_double = false;
  bool single_hit_violation = false;
};

SharedFeatureHits shared_feature_hits(const CaseContext& ctx, const PatchTopology& topo,
                                      const std::vector<std::array<bool, 3>>& open,
                                      std::span<const std::optional<KernelHit>> hits) {
  SharedFeatureHits out;
  const std::size_t n = ctx.triangles.size();
  // The vertices already counted: every pair through one vertex (a fan's hub) finds the
  // same count and the same inner flag, so each vertex is counted once. A list this short
  // holds the vertices of almost every case; past it a vertex is counted again, which
  // changes nothing.
  constexpr int kSeen = 8;
  int seen[kSeen], seen_count = 0;
  for (const std::uint32_t i : ctx.feature_pairs) {
    const oracle::PairResult& r = ctx.oracle[i];
    if (topo.edge_id[i][0] < 0) continue;  // triangle not part of this topology
    int zero[2], nz = 0;
    for (int k = 0; k < 3; ++k)
      if (r.edge_sign[k] == 0 && nz < 2) zero[nz++] = k;
    if (nz == 1) {
      const int e = topo.edge_id[i][zero[0]];
      if (topo.edge_use[e] < 2) continue;
      const auto [s0, s1] = topo.edge_slots[e];
      const int count = int(hits[std::size_t(s0 / 3)].has_value()) + int(hits[std::size_t(s1 / 3)].has_value());
      if (open[i][zero[0]]) {
        out.silhouette_double |= count == 2;
      } else {
        out.inner_edge_double |= count == 2;
        out.single_hit_violation |= count != 1;
      }
    } else if (nz == 2) {
      const int v = topo.vertex_id[i][3 - zero[0] - zero[1]];
      if (topo.vertex_use[v] < 2 || std::find(seen, seen + seen_count, v) != seen + seen_count) continue;
      if (seen_count < kSeen) seen[seen_count++] = v;
      int count = 0;
      bool inner = true;
      for (std::size_t j = 0; j < n; ++j) {
        const auto& ids = topo.vertex_id[j];
        for (int c = 0; c < 3; ++c) {
          if (ids[c] != v) continue;
          count += hits[j].has_value();
          // The two edges of triangle j at corner c are the ones opposite its other corners.
          inner = inner && !open[j][(c + 1) % 3] && !open[j][(c + 2) % 3];
        }
      }
      if (inner) {
        out.inner_vertex_double |= count > 1;
        out.single_hit_violation |= count != 1;
      } else {
        out.boundary_vertex_double |= count > 1;
      }
    }
  }
  return out;
}

// A crack lies outside the paper's premise when some triangle the ray may hit (an exact
// hit, or a pair in band) has a pair outside it: that triangle's float computation, which
// the crack is a failure of, underflows or overflows.
bool crack_outside_premise(const CaseContext& ctx, bool cull) {
  for (const oracle::PairResult& r : ctx.oracle) {
    const bool may_hit = (oracle::is_hit(r.category) && (!cull || r.facing > 0)) || (cull ? r.in_band_cull : r.in_band);
    if (may_hit && !r.premise.holds()) return true;
  }
  return false;
}

}  // namespace

void make_case_context(std::span<const Triangle> tris, std::span<const oracle::PairResult> oracle,
                       CaseContext& ctx) {
  analyze_patch(tris, {}, ctx.all);
  finish_case_context(tris, oracle, ctx);
}

void finish_case_context(std::span<const Triangle> tris, std::span<const oracle::PairResult> oracle,
                         CaseContext& ctx) {
  ctx.triangles = tris;
  ctx.oracle = oracle;
  ctx.front_flags.resize(tris.size());
  ctx.pair_flags.resize(tris.size());
  ctx.in_band.resize(tris.size());
  ctx.in_band_cull.resize(tris.size());
  ctx.feature_pairs.clear();
  ctx.pairs_outside_premise = 0;
  bool all_front = true;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const oracle::PairResult& r = oracle[i];
    ctx.front_flags[i] = r.facing > 0;
    all_front = all_front && ctx.front_flags[i];
    const bool hit = oracle::is_hit(r.category), outside_premise = !r.premise.holds();
    ctx.pair_flags[i] = std::uint8_t((hit ? kExpectedHit : 0) | (hit && r.facing > 0 ? kExpectedHitCull : 0) |
                                     (outside_premise ? kOutsidePremise : 0));
    ctx.in_band[i] = r.in_band;
    ctx.in_band_cull[i] = r.in_band_cull;
    if (r.category == Category::edge || r.category == Category::vertex) ctx.feature_pairs.push_back(std::uint32_t(i));
    ctx.pairs_outside_premise += outside_premise;
  }
  open_edges(ctx.all, oracle, ctx.open_all);
  if (all_front) {
    ctx.front = ctx.all;
    ctx.open_front = ctx.open_all;
  } else {
    restrict_patch(ctx.all, ctx.front_flags, ctx.front);
    open_edges(ctx.front, oracle, ctx.open_front);
  }
}

CaseContext make_case_context(std::span<const Triangle> tris,
                              std::span<const oracle::PairResult> oracle) {
  CaseContext ctx;
  make_case_context(tris, oracle, ctx);
  return ctx;
}

VerdictMask decide_verdicts(const CaseContext& ctx, bool cull, std::span<const std::optional<KernelHit>> hits,
                            Counts& into) {
  const std::uint8_t expected_bit = cull ? kExpectedHitCull : kExpectedHit;
  const std::vector<char>& band = cull ? ctx.in_band_cull : ctx.in_band;
  // This case's counts, added to `into` at the end.
  std::uint64_t false_negatives = 0, false_positives = 0, boundary_misses = 0, boundary_hits = 0;
  std::uint64_t fn_outside_premise = 0, fp_outside_premise = 0, nonfinite_results = 0, t_error_ulps_max = 0;
  bool any_hit = false;
  for (std::size_t i = 0; i < ctx.triangles.size(); ++i) {
    const std::uint8_t f = ctx.pair_flags[i];
    const bool expected = f & expected_bit;
    const bool got = hits[i].has_value();
    // Most pairs are misses the kernel agrees with: nothing to count.
    if (!got && !expected) continue;
    const bool in_band = band[i] != 0;
    const bool outside_premise = f & kOutsidePremise;
    any_hit |= got;
    if (got && !expected) {
      ++(in_band ? boundary_hits : false_positives);
      fp_outside_premise += !in_band && outside_premise;
    }
    if (!got && expected) {
      ++(in_band ? boundary_misses : false_negatives);
      fn_outside_premise += !in_band && outside_premise;
    }
    if (got) {
      const KernelHit& h = *hits[i];
      if (!std::isfinite(h.t) || !std::isfinite(h.u) || !std::isfinite(h.v) || !std::isfinite(h.w)) {
        ++nonfinite_results;
      } else if (f & kExpectedHit) {
        t_error_ulps_max = std::max(t_error_ulps_max, ulps_between(h.t, ctx.oracle[i].t));
      }
    }
  }
  const PatchTopology& topo = cull ? ctx.front : ctx.all;
  const auto& open = cull ? ctx.open_front : ctx.open_all;
  const bool crack = !any_hit && must_hit(ctx, open, cull);
  const SharedFeatureHits shared = shared_feature_hits(ctx, topo, open, hits);
  // One crossing counted twice; two hits at a silhouette, where the ray touches the
  // surface, are reported apart and are not one.
  const bool double_hit = shared.inner_edge_double || shared.inner_vertex_double || shared.boundary_vertex_double;
  Counts& c = into;
  c.cases += 1;
  c.pairs += ctx.triangles.size();
  c.pairs_outside_premise += ctx.pairs_outside_premise;
  c.false_negatives += false_negatives;
  c.false_positives += false_positives;
  c.boundary_misses += boundary_misses;
  c.boundary_hits += boundary_hits;
  c.false_negatives_outside_premise += fn_outside_premise;
  c.false_positives_outside_premise += fp_outside_premise;
  c.nonfinite_results += nonfinite_results;
  c.t_error_ulps_max = std::max(c.t_error_ulps_max, t_error_ulps_max);
  c.cracks += crack;
  c.cracks_outside_premise += crack && crack_outside_premise(ctx, cull);
  c.double_hits_inner_edge += shared.inner_edge_double;
  c.double_hits_silhouette_edge += shared.silhouette_double;
  c.double_hits_inner_vertex += shared.inner_vertex_double;
  c.double_hits_boundary_vertex += shared.boundary_vertex_double;
  c.double_hits += double_hit;
  c.single_hit_violations += shared.single_hit_violation;
  auto bit = [](Verdict v, bool failed) { return VerdictMask(failed) << int(v); };
  return bit(Verdict::false_negative, false_negatives > 0) | bit(Verdict::false_positive, false_positives > 0) |
         bit(Verdict::crack, crack) | bit(Verdict::double_hit, double_hit) |
         bit(Verdict::nonfinite_result, nonfinite_results > 0) |
         bit(Verdict::single_hit_violation, shared.single_hit_violation);
}

}  // namespace wtcheck
