#include "verify/pair_claims.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "generators/generator.h"
#include "generators/rng.h"
#include "geometry/shear_axes.h"
#include "io/atomic_file.h"
#include "io/case_io.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"
#include "judge/judge.h"
#include "judge/sign_checks.h"
#include "verify/exact_shear.h"

namespace wtcheck {
namespace {

// Claim keys with a counterexample slot, in ledger order.
enum Slot { kConservative, kAnticommutative, kSharedSignMismatch, kFallbackWide, kFallbackCast, kDegenerateHit, kDegenerateHitOutsideBand,
            kDetZero, kShearNormal, kShearUnderflow, kSxRange, kProducts, kSlots };

// Cases per unit of work: generators differ a lot in cost, so work is handed out by chunk.
constexpr std::uint64_t kChunk = 512;

struct Stats {
  std::uint64_t cases = 0, pairs = 0, fallbacks = 0;
  SignViolations sign;
  std::uint64_t degenerate_pairs = 0, degenerate_hits = 0, degenerate_hits_outside_band = 0;
  std::uint64_t edge_pass_pairs = 0, det_zero_not_parallel = 0, parallel_pairs = 0, parallel_det_nonzero = 0;
  std::uint64_t shear_coords = 0, shear_underflow_coords = 0, shear_normal_violations = 0,
                shear_underflow_violations = 0;
  double shear_max_ratio_normal = 0, shear_max_ratio_underflow = 0;
  std::uint64_t rays = 0, sx_below_half = 0, sx_above_one = 0;
  std::uint64_t products = 0, products_inexact = 0;
  // Shared edges traversed in opposite directions whose single-precision values are +0
  // from both triangles: equal as numbers, not bitwise negations.
  std::uint64_t shared_zero_edges = 0;
  // The paper's premise (oracle/premise.h): pairs outside it, and the robust hits (outside
  // the band) the watertight kernel misses outside it and inside it. Campaigns count the
  // same misses as false_negatives_outside_premise.
  std::uint64_t outside_premise = 0, misses_outside_premise = 0, misses_inside_premise = 0;
  std::array<std::optional<std::uint64_t>, kSlots> first;  // lowest failing case index

  // Sums and maxima, and the lowest failing index per slot: the same whatever the order.
  Stats& operator+=(const Stats& o) {
    cases += o.cases, pairs += o.pairs, fallbacks += o.fallbacks;
    sign += o.sign;
    degenerate_pairs += o.degenerate_pairs, degenerate_hits += o.degenerate_hits;
    degenerate_hits_outside_band += o.degenerate_hits_outside_band;
    edge_pass_pairs += o.edge_pass_pairs, det_zero_not_parallel += o.det_zero_not_parallel;
    parallel_pairs += o.parallel_pairs, parallel_det_nonzero += o.parallel_det_nonzero;
    shear_coords += o.shear_coords, shear_underflow_coords += o.shear_underflow_coords;
    shear_normal_violations += o.shear_normal_violations, shear_underflow_violations += o.shear_underflow_violations;
    shear_max_ratio_normal = std::max(shear_max_ratio_normal, o.shear_max_ratio_normal);
    shear_max_ratio_underflow = std::max(shear_max_ratio_underflow, o.shear_max_ratio_underflow);
    rays += o.rays, sx_below_half += o.sx_below_half, sx_above_one += o.sx_above_one;
    products += o.products, products_inexact += o.products_inexact;
    shared_zero_edges += o.shared_zero_edges;
    outside_premise += o.outside_premise, misses_outside_premise += o.misses_outside_premise;
    misses_inside_premise += o.misses_inside_premise;
    for (int k = 0; k < kSlots; ++k)
      if (o.first[k] && (!first[k] || *o.first[k] < *first[k])) first[k] = o.first[k];
    return *this;
  }
};

void note(Stats& s, Slot slot, std::uint64_t index) {
  if (!s.first[slot] || index < *s.first[slot]) s.first[slot] = index;
}

// Claim 5 on one coordinate: x' from the kernel against the exact (x - Px) - (Dx/Dz)(z - Pz).
void shear_check(float computed, float x, float px, float z, float pz, float dx, float dz, Stats& s, std::uint64_t index) {
  const ShearCheck r = check_shear_coordinate(computed, x, px, z, pz, dx, dz);
  ++s.shear_coords;
  s.shear_underflow_coords += r.underflow;
  if (r.underflow) {
    s.shear_max_ratio_underflow = std::max(s.shear_max_ratio_underflow, r.ratio);
    if (r.violated) ++s.shear_underflow_violations, note(s, kShearUnderflow, index);
  } else {
    s.shear_max_ratio_normal = std::max(s.shear_max_ratio_normal, r.ratio);
    if (r.violated) ++s.shear_normal_violations, note(s, kShearNormal, index);
  }
}

void product_check(float a, float b, Stats& s, std::uint64_t index) {
  if (!std::isfinite(a) || !std::isfinite(b)) return;
  ++s.products;
  if (!float_product_exact_in_double(a, b)) ++s.products_inexact, note(s, kProducts, index);
}

void check_case(const Case& c, std::uint64_t index, const KernelInfo& wt, std::vector<EdgeSample>& samples,
                std::vector<std::optional<KernelHit>>& hits, Stats& s) {
  ++s.cases;
  const std::size_t n = c.triangles.size();
  samples.resize(n);
  hits.assign(n, std::nullopt);
  KernelStats ks;
  wt.impl->intersect(c.ray, c.triangles, hits, ks);
  s.fallbacks += ks.fallbacks;
  const ShearAxes ax = shear_axes(c.ray.dir);
  ++s.rays;
  const float sx = c.ray.dir[ax.kx] / c.ray.dir[ax.kz], sy = c.ray.dir[ax.ky] / c.ray.dir[ax.kz];
  if (std::fabs(sx) < 0.5f || std::fabs(sy) < 0.5f) ++s.sx_below_half, note(s, kSxRange, index);
  if (std::fabs(sx) > 1.0f || std::fabs(sy) > 1.0f) ++s.sx_above_one;
  SignViolations sv;
  oracle::Stats os;
  // The oracle on every triangle and the patch context, as the judge sees the case.
  thread_local CaseFacts facts;
  facts.establish(c, os);
  for (std::size_t t = 0; t < n; ++t) {
    ++s.pairs;
    const EdgeSample& e = samples[t] = wt.edges(c.ray, c.triangles[t]);
    SignViolations one;
    check_edge_signs(e, one);
    if (one.conservative) note(s, kConservative, index);
    if (one.fallback_wide) note(s, kFallbackWide, index);
    if (one.fallback_cast) note(s, kFallbackCast, index);
    sv += one;
    // Claim 4: det == 0 exactly for parallel rays and degenerate triangles.
    const oracle::PairResult& r = facts.oracle()[t];
    const bool robust_miss = oracle::is_hit(r.category) && !r.in_band && !hits[t];
    s.outside_premise += !r.premise.holds();
    s.misses_outside_premise += robust_miss && !r.premise.holds();
    s.misses_inside_premise += robust_miss && r.premise.holds();
    const bool degenerate = r.category == oracle::Category::degenerate;
    const bool parallel = r.category == oracle::Category::parallel;
    s.degenerate_pairs += degenerate;
    if (degenerate && hits[t]) ++s.degenerate_hits, note(s, kDegenerateHit, index);
    // What the kernel's guarantee forbids: a hit the band does not forgive.
    if (degenerate && hits[t] && !r.in_band) ++s.degenerate_hits_outside_band, note(s, kDegenerateHitOutsideBand, index);
    const bool any_neg = e.U < 0 || e.V < 0 || e.W < 0, any_pos = e.U > 0 || e.V > 0 || e.W > 0;
    if (!(any_neg && any_pos)) {  // the two-sided edge test passed: det is evaluated
      ++s.edge_pass_pairs;
      const float det = e.U + e.V + e.W;
      if (det == 0.0f && !parallel && !degenerate) ++s.det_zero_not_parallel, note(s, kDetZero, index);
      if (parallel) {
        ++s.parallel_pairs;
        s.parallel_det_nonzero += det != 0.0f;
      }
    }
    // Claim 5 on the three vertices, x and y.
    const float* o = &c.ray.org[0];
    const float* d = &c.ray.dir[0];
    const float cx[3] = {e.Ax, e.Bx, e.Cx}, cy[3] = {e.Ay, e.By, e.Cy};
    for (int v = 0; v < 3; ++v) {
      const Vec3f& p = c.triangles[t][v];
      if (!std::isfinite(cx[v]) || !std::isfinite(cy[v])) continue;
      shear_check(cx[v], p[ax.kx], o[ax.kx], p[ax.kz], o[ax.kz], d[ax.kx], d[ax.kz], s, index);
      shear_check(cy[v], p[ax.ky], o[ax.ky], p[ax.kz], o[ax.kz], d[ax.ky], d[ax.kz], s, index);
    }
    // The fallback's premise: the products of the edge functions are exact in double.
    product_check(e.Cx, e.By, s, index);
    product_check(e.Cy, e.Bx, s, index);
    product_check(e.Ax, e.Cy, s, index);
    product_check(e.Ay, e.Cx, s, index);
    product_check(e.Bx, e.Ay, s, index);
    product_check(e.By, e.Ax, s, index);
  }
  const std::uint64_t before = sv.anticommutative + sv.shared_sign_mismatch, mismatches = sv.shared_sign_mismatch;
  const PatchTopology& topo = facts.context().all;
  check_shared_edges(topo, samples, sv);
  for (const auto& [a, b] : topo.shared_pairs) {
    const float x = single_edge_value(samples[std::size_t(a / 3)], a % 3), y = single_edge_value(samples[std::size_t(b / 3)], b % 3);
    s.shared_zero_edges += topo.opposite(a, b) && x == 0.0f && y == 0.0f && !std::signbit(x) && !std::signbit(y);
  }
  if (sv.anticommutative + sv.shared_sign_mismatch > before) note(s, kAnticommutative, index);
  if (sv.shared_sign_mismatch > mismatches) note(s, kSharedSignMismatch, index);
  s.sign += sv;
}

// Products of floats from every class (zero, subnormal, normal, near overflow), drawn
// from random bit patterns.
void random_products(std::uint64_t seed, std::uint64_t n, Stats& s) {
  Rng r = case_rng(seed, "float_products", 0);
  for (std::uint64_t i = 0; i < n; ++i) {
    const float a = std::bit_cast<float>(std::uint32_t(r.next()));
    const float b = std::bit_cast<float>(std::uint32_t(r.next()));
    product_check(a, b, s, i);
  }
}

Claim make(const char* id, const char* section, const char* claim, std::string method, bool kernel_depends) {
  Claim c;
  c.id = id;
  c.section = section;
  c.claim = claim;
  c.method = std::move(method);
  c.kernel_depends = kernel_depends;
  return c;
}

}  // namespace

std::vector<Claim> check_pair_claims(const PairClaimsConfig& cfg) {
  const KernelInfo& wt = cfg.kernel ? *cfg.kernel : *find_kernel("watertight");
  const auto gens = all_generators();
  // Chunks of one generator's cases, generator-major; each thread sums into its own
  // per-generator Stats, merged afterwards (sums, maxima, lowest indices: thread-count free).
  const std::uint64_t chunks_per_gen = (cfg.cases + kChunk - 1) / kChunk;
  const std::uint64_t total_chunks = chunks_per_gen * gens.size();
  const unsigned threads = std::max(1u, cfg.threads);
  std::vector<std::vector<Stats>> per_thread(threads, std::vector<Stats>(gens.size()));
  std::atomic<std::uint64_t> next{0}, done{0};
  auto worker = [&](unsigned tid) {
    std::vector<EdgeSample> samples;
    std::vector<std::optional<KernelHit>> hits;
    Case c;
    for (std::uint64_t chunk; (chunk = next.fetch_add(1)) < total_chunks;) {
      const std::size_t g = std::size_t(chunk / chunks_per_gen);
      const std::uint64_t first = (chunk % chunks_per_gen) * kChunk, end = std::min(cfg.cases, first + kChunk);
      for (std::uint64_t i = first; i < end; ++i) {
        gens[g].fill(cfg.seed, i, c);
        check_case(c, i, wt, samples, hits, per_thread[tid][g]);
      }
      const std::uint64_t d = done.fetch_add(end - first) + (end - first);
      if (cfg.progress) cfg.progress(d, cfg.cases * gens.size());
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  std::vector<Stats> per_gen(gens.size());
  for (const auto& mine : per_thread)
    for (std::size_t g = 0; g < gens.size(); ++g) per_gen[g] += mine[g];
  Stats products;
  random_products(cfg.seed, 4 * cfg.cases, products);

  // Totals, per-generator tables and the first counterexample of each slot (the lowest
  // generator, then the lowest case index).
  Stats tot;
  nlohmann::json by_gen = nlohmann::json::object();
  std::array<std::optional<std::pair<std::size_t, std::uint64_t>>, kSlots> first;
  for (std::size_t g = 0; g < gens.size(); ++g) {
    const Stats& s = per_gen[g];
    tot += s;
    for (int k = 0; k < kSlots; ++k)
      if (s.first[k] && !first[k]) first[k] = std::pair{g, *s.first[k]};
    by_gen[std::string(gens[g].name)] = {
        {"cases", s.cases}, {"pairs", s.pairs}, {"fallbacks", s.fallbacks},
        {"fallbacks_per_million_pairs", s.pairs ? 1e6 * double(s.fallbacks) / double(s.pairs) : 0.0},
        {"sign_conservative", s.sign.conservative}, {"anticommutative", s.sign.anticommutative},
        {"shared_sign_mismatch", s.sign.shared_sign_mismatch}, {"fallback_wide", s.sign.fallback_wide},
        {"fallback_cast", s.sign.fallback_cast}, {"exact_zero_edges", s.sign.exact_zero_edges},
        {"degenerate_pairs", s.degenerate_pairs}, {"degenerate_hits", s.degenerate_hits},
        {"degenerate_hits_outside_band", s.degenerate_hits_outside_band},
        {"det_zero_not_parallel", s.det_zero_not_parallel}, {"parallel_det_nonzero", s.parallel_det_nonzero},
        {"shear_coords", s.shear_coords}, {"shear_normal_violations", s.shear_normal_violations},
        {"shear_underflow_violations", s.shear_underflow_violations},
        {"shear_max_ratio_normal", s.shear_max_ratio_normal}, {"shear_max_ratio_underflow", s.shear_max_ratio_underflow},
        {"rays_with_shear_below_half", s.sx_below_half}, {"pairs_outside_premise", s.outside_premise},
        {"false_negatives_outside_premise", s.misses_outside_premise},
        {"false_negatives_inside_premise", s.misses_inside_premise}};
  }
  const std::filesystem::path evidence = "pair_claims.json";
  write_file_atomic(cfg.out / evidence, nlohmann::json{{"cases_per_generator", cfg.cases}, {"seed", cfg.seed},
                                                       {"generators", by_gen}}.dump(2) + "\n");
  auto counterexample = [&](Slot slot, const char* id) -> std::string {
    if (!first[slot]) return "";
    const Case c = gens[first[slot]->first].make(cfg.seed, first[slot]->second);
    const std::string file = fmt::format("counterexamples/{}.json", id);
    write_file_atomic(cfg.out / file, case_to_json(c).dump(2) + "\n");
    return file;
  };
  const std::string on = fmt::format("exact check on {} cases ({} pairs) from all {} generators", tot.cases, tot.pairs,
                                     gens.size());
  auto verdict = [](Claim& c, std::uint64_t bad, std::string result) {
    c.status = bad ? ClaimStatus::refuted : ClaimStatus::holds;
    c.result = std::move(result);
  };
  std::vector<Claim> out;

  Claim c1 = make("sign_conservative", "3.1",
                  "A nonzero single-precision edge function U, V or W never has the opposite sign of the exact edge "
                  "function of the same float transformed vertices; exact ties may come out as 0.",
                  on + ", exact signs in integer arithmetic", true);
  verdict(c1, tot.sign.conservative,
          fmt::format("{} wrong signs in {} edge values ({} exact ties)", tot.sign.conservative, 3 * tot.pairs,
                      tot.sign.exact_zero_edges));
  c1.counterexample = counterexample(kConservative, "sign_conservative");
  out.push_back(c1);

  Claim c2 = make("anticommutativity", "3.1",
                  "An edge shared by two triangles gets exactly negated single-precision values from the two, so both "
                  "decide the same side.",
                  on + " (every bitwise-shared edge of a case)", true);
  verdict(c2, tot.sign.anticommutative + tot.sign.shared_sign_mismatch,
          fmt::format("{} values not negated, {} sign disagreements; {} opposite shared edges were +0 from both "
                      "triangles (equal as numbers, not bitwise negations)",
                      tot.sign.anticommutative, tot.sign.shared_sign_mismatch, tot.shared_zero_edges));
  c2.data["shared_zero_edges"] = tot.shared_zero_edges;
  c2.counterexample = counterexample(kAnticommutative, "anticommutativity");
  // No crack needs the values to be negations bit for bit, only the two triangles' edge
  // tests to take the same side.
  c2.guarantee = Claim::Guarantee{
      "On every edge shared bit for bit by two triangles, the signs the two triangles' edge tests use (after the "
      "fallback) put the ray on the same side of the edge.",
      tot.sign.shared_sign_mismatch ? ClaimStatus::refuted : ClaimStatus::holds,
      fmt::format("{} sign disagreements", tot.sign.shared_sign_mismatch),
      counterexample(kSharedSignMismatch, "anticommutativity_sign_mismatch")};
  out.push_back(c2);

  Claim c3 = make("fallback_exact", "3.2",
                  "When an edge function is 0 in single precision, the double fallback decides its sign exactly.",
                  on + ", the fallback's double values against exact integer signs", true);
  verdict(c3, tot.sign.fallback_wide, fmt::format("{} wrong signs among fallback values; {} fallbacks", tot.sign.fallback_wide,
                                                  tot.fallbacks));
  c3.counterexample = counterexample(kFallbackWide, "fallback_exact");
  out.push_back(c3);

  Claim c3b = make("fallback_cast", "3.2 / Appendix A",
                   "The fallback's result, cast back to float as in the paper's code, keeps the exact sign.",
                   on + ": the float values the edge tests use after a fallback", false);
  verdict(c3b, tot.sign.fallback_cast,
          fmt::format("{} edge values whose exact sign is lost by the cast (a double below 2^-150 becomes 0: "
                      "the edge then counts as inside, conservatively)",
                      tot.sign.fallback_cast));
  const std::string premise_cost = fmt::format(
      "; what underflow costs: {} of the {} pairs checked lie outside the paper's premise (oracle/premise.h), where "
      "the watertight kernel misses {} robust hits ({} inside it); campaigns count them as "
      "false_negatives_outside_premise (docs/band.md)",
      tot.outside_premise, tot.pairs, tot.misses_outside_premise, tot.misses_inside_premise);
  const nlohmann::json premise_data = {{"pairs_outside_premise", tot.outside_premise},
                                       {"false_negatives_outside_premise", tot.misses_outside_premise},
                                       {"false_negatives_inside_premise", tot.misses_inside_premise}};
  c3b.result += premise_cost;
  c3b.data = premise_data;
  c3b.counterexample = counterexample(kFallbackCast, "fallback_cast");
  out.push_back(c3b);

  Claim c4 = make("det_zero_degenerate", "3.1",
                  "Degenerate triangles (a point or a segment) never report a hit: all edge functions are 0 and det = 0.",
                  on + ", exact degeneracy from the CGAL oracle", true);
  verdict(c4, tot.degenerate_hits, fmt::format("{} hits on {} degenerate pairs", tot.degenerate_hits, tot.degenerate_pairs));
  c4.counterexample = counterexample(kDegenerateHit, "det_zero_degenerate");
  // The shear rounds the vertices it transforms, so an exactly degenerate triangle can
  // become a float sliver that is hit: the paper's own perturbation, inside the band.
  // What watertightness needs is that no such hit lies outside it.
  c4.guarantee = Claim::Guarantee{
      "No hit on an exactly degenerate triangle lies outside the tolerance band (a hit inside it is a vertex "
      "perturbation Section 3.3 allows).",
      tot.degenerate_hits_outside_band ? ClaimStatus::refuted : ClaimStatus::holds,
      fmt::format("{} of the {} hits on degenerate pairs lie outside the band", tot.degenerate_hits_outside_band,
                  tot.degenerate_hits),
      counterexample(kDegenerateHitOutsideBand, "det_zero_degenerate_outside_band")};
  c4.data = {{"degenerate_pairs", tot.degenerate_pairs}, {"degenerate_hits", tot.degenerate_hits},
             {"degenerate_hits_outside_band", tot.degenerate_hits_outside_band}};
  out.push_back(c4);

  Claim c4b = make("det_zero_parallel", "3.1",
                   "det = U + V + W is 0 exactly when the ray is parallel to the triangle's plane (or the triangle is "
                   "degenerate), among pairs that pass the edge test.",
                   on + ": float det against the exact category", false);
  verdict(c4b, tot.det_zero_not_parallel,
          fmt::format("{} pairs with det = 0 that are not parallel nor degenerate; {} of {} exactly parallel pairs have "
                      "det != 0 in float ({} pairs passed the edge test)",
                      tot.det_zero_not_parallel, tot.parallel_det_nonzero, tot.parallel_pairs, tot.edge_pass_pairs));
  c4b.counterexample = counterexample(kDetZero, "det_zero_parallel");
  out.push_back(c4b);

  Claim c5 = make("shear_bound", "3.3",
                  "The float sheared coordinate x' = (x - Px) - Sx (z - Pz) differs from the exact one by at most "
                  "5 eps (|x - Px| + |z - Pz|), eps = 2^-24.",
                  on + ", every vertex coordinate decided exactly in GMP integers (floats scaled by 2^149; verify/exact_shear.h, "
                  "cross-checked against Boost.Multiprecision rationals in the tests)", false);
  verdict(c5, tot.shear_normal_violations,
          fmt::format("{} violations in {} coordinates without underflow; largest error {:.4f} of the bound",
                      tot.shear_normal_violations, tot.shear_coords - tot.shear_underflow_coords, tot.shear_max_ratio_normal));
  c5.counterexample = counterexample(kShearNormal, "shear_bound");
  c5.data = {{"coordinates", tot.shear_coords - tot.shear_underflow_coords},
             {"violations", tot.shear_normal_violations},
             {"max_error_over_bound", tot.shear_max_ratio_normal}};
  out.push_back(c5);

  Claim c5u = make("shear_bound_underflow", "3.3",
                   "The same bound where an intermediate value is subnormal (the paper's relative-error model assumes "
                   "no underflow).",
                   on + ", coordinates with a subnormal intermediate", false);
  verdict(c5u, tot.shear_underflow_violations,
          fmt::format("{} violations in {} coordinates with underflow; largest error {} of the bound",
                      tot.shear_underflow_violations, tot.shear_underflow_coords,
                      std::isinf(tot.shear_max_ratio_underflow) ? std::string("inf (bound 0, error > 0)")
                                                                : fmt::format("{:.4g}", tot.shear_max_ratio_underflow)));
  c5u.result += premise_cost;
  c5u.data = premise_data;
  c5u.counterexample = counterexample(kShearUnderflow, "shear_bound_underflow");
  out.push_back(c5u);

  Claim c6 = make("shear_range", "3.3",
                  "|Sx| and |Sy| lie in [1/2, 1], as the text states before bounding |Sx (z - Pz)| by |z - Pz|.",
                  on + ": the shear constants of every ray", false);
  verdict(c6, tot.sx_below_half,
          fmt::format("{} of {} rays have |Sx| or |Sy| below 1/2 (0 for axis-parallel rays); {} above 1. The bound "
                      "only needs |Sx|, |Sy| <= 1, which the choice of kz guarantees",
                      tot.sx_below_half, tot.rays, tot.sx_above_one));
  c6.counterexample = counterexample(kSxRange, "shear_range");
  out.push_back(c6);

  Claim c12 = make("float_products_exact", "3.2",
                   "The product of two floats is exact in double (53 >= 2 x 24 bits, and the exponent range of double "
                   "holds every such product, subnormals included).",
                   fmt::format("exact check (GMP integers) on the {} edge-function products of the cases above and {} products "
                               "of random float bit patterns",
                               tot.products, products.products),
                   true);
  verdict(c12, tot.products_inexact + products.products_inexact,
          fmt::format("{} inexact products", tot.products_inexact + products.products_inexact));
  c12.counterexample = counterexample(kProducts, "float_products_exact");
  out.push_back(c12);

  Claim c10 = make("fallback_rate", "3.2",
                   "The double fallback runs about once per million intersections (in the paper's test scenes).",
                   "measured per generator (pair_claims.json) and per scene (scene_claims.json)", false);
  c10.status = ClaimStatus::measured;
  c10.result = fmt::format("{:.1f} fallbacks per million pairs over all generators (adversarial by design)",
                           tot.pairs ? 1e6 * double(tot.fallbacks) / double(tot.pairs) : 0.0);
  out.push_back(c10);

  for (Claim& c : out) {
    c.evidence.push_back(evidence.string());
    if (!c.counterexample.empty()) c.evidence.push_back(c.counterexample);
    if (c.guarantee && !c.guarantee->counterexample.empty()) c.evidence.push_back(c.guarantee->counterexample);
  }
  return out;
}

}  // namespace wtcheck
