// `wtcheck verify`'s two forms of a claim and its thread independence: a refuted literal
// form is a finding, a refuted guarantee form fails the gate (negative control: a planted
// kernel that hits exactly degenerate triangles outside the band), and the pair claims
// come out the same, counterexamples included, whatever the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <bit>
#include <cmath>

#include <boost/multiprecision/gmp.hpp>
#include <nlohmann/json.hpp>

#include "campaign/campaign.h"
#include "generators/generator.h"
#include "generators/rng.h"
#include "io/case_io.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"
#include "reports/claims_parse.h"
#include "forwarding_kernel.h"
#include "reports/claims_report.h"
#include "verify/exact_shear.h"
#include "verify/pair_claims.h"

namespace wtcheck {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The watertight kernel, except that it reports a hit at t = 1 on every exactly degenerate
// triangle (the oracle decides): hits no vertex perturbation in the band explains.
class DegenerateHitter final : public testing::ForwardingKernel {
 public:
  using ForwardingKernel::ForwardingKernel;
  void intersect(const Ray& ray, std::span<const Triangle> tris, std::span<std::optional<KernelHit>> out,
                 KernelStats& stats) const override {
    inner().intersect(ray, tris, out, stats);
    oracle::Stats os;
    for (std::size_t i = 0; i < tris.size(); ++i)
      if (oracle::classify(ray, tris[i], os).category == oracle::Category::degenerate) out[i] = KernelHit{1.0f, 0, 0, 1};
  }
};

json ledger_of(const std::vector<Claim>& claims) {
  Ledger l;
  l.claims = claims;
  l.build = this_build();
  return ledger_to_json(l);
}

const json& claim(const json& ledger, const std::string& id) {
  for (const json& c : ledger.at("claims"))
    if (c.at("id") == id) return c;
  throw std::runtime_error("no claim " + id);
}

class VerifyGuarantee : public ::testing::Test {
 protected:
  fs::path dir(const std::string& name) {
    const fs::path d = fs::path(::testing::TempDir()) / ("wtcheck_verify_guarantee_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }
};

TEST_F(VerifyGuarantee, APlantedHitOnDegenerateTrianglesOutsideTheBandBreaksTheGuarantee) {
  const KernelInfo& wt = *find_kernel("watertight");
  const DegenerateHitter planted_impl(*wt.impl);
  KernelInfo planted = wt;
  planted.name = "degenerate_hitter";
  planted.impl = &planted_impl;
  PairClaimsConfig cfg;
  cfg.cases = 3000;
  cfg.seed = 1;
  cfg.threads = 2;
  cfg.out = dir("planted");
  cfg.kernel = &planted;
  const json bad = ledger_of(check_pair_claims(cfg));
  const json& d = claim(bad, "det_zero_degenerate");
  ASSERT_GT(d.at("data").at("degenerate_pairs").get<std::uint64_t>(), 0u) << "no degenerate pair to plant a hit on";
  EXPECT_EQ(d.at("status"), "refuted");
  EXPECT_EQ(d.at("guarantee").at("status"), "refuted");
  EXPECT_GT(d.at("data").at("degenerate_hits_outside_band").get<std::uint64_t>(), 0u);
  // Read back as `wtcheck report` reads claims.json, the claim breaks the guarantee.
  const std::vector<std::string> broken = broken_guarantees(ledger_from_json(bad, "claims.json"));
  EXPECT_NE(std::find(broken.begin(), broken.end(), "det_zero_degenerate"), broken.end());
  // Its counterexample replays: a degenerate triangle the planted kernel hits, outside the band.
  ASSERT_TRUE(d.at("guarantee").at("counterexample").is_string());
  const Case c = load_case(cfg.out / d.at("guarantee").at("counterexample").get<std::string>());
  oracle::Stats os;
  bool found = false;
  for (const Triangle& t : c.triangles) {
    const oracle::PairResult r = oracle::classify(c.ray, t, os);
    found = found || (r.category == oracle::Category::degenerate && !r.in_band);
  }
  EXPECT_TRUE(found);

  // The shipped kernel on the same cases: the guarantee holds, nothing is broken.
  cfg.kernel = nullptr;
  cfg.out = dir("shipped");
  const json good = ledger_of(check_pair_claims(cfg));
  EXPECT_EQ(claim(good, "det_zero_degenerate").at("guarantee").at("status"), "holds");
  EXPECT_TRUE(broken_guarantees(ledger_from_json(good, "claims.json")).empty());
}

// The case that refutes det_zero_degenerate's literal form at --cases 200000 --seed 5
// (docs/claims.md): watertight hits an exactly degenerate triangle, inside the band.
TEST_F(VerifyGuarantee, TheCorpusSliverIsADegenerateHitInsideTheBand) {
  const Case c = load_case(WTCHECK_SOURCE_DIR "/tests/corpus/watertight_degenerate_sliver_in_band.json");
  EXPECT_EQ(case_to_json(c), case_to_json(find_generator("large_offset")->make(5, 92852)));  // the generator's case
  std::vector<std::optional<KernelHit>> hits(c.triangles.size());
  KernelStats ks;
  find_kernel("watertight")->impl->intersect(c.ray, c.triangles, hits, ks);
  oracle::Stats os;
  std::size_t degenerate_hits = 0;
  for (std::size_t i = 0; i < c.triangles.size(); ++i) {
    const oracle::PairResult r = oracle::classify(c.ray, c.triangles[i], os);
    if (r.category != oracle::Category::degenerate || !hits[i]) continue;
    ++degenerate_hits;
    EXPECT_TRUE(r.in_band) << i;
    EXPECT_EQ(hits[i]->t, 1.0f);
  }
  EXPECT_EQ(degenerate_hits, 1u);
}

TEST_F(VerifyGuarantee, ARefutedLiteralFormAloneIsAFindingNotAFailure) {
  Claim c;
  c.id = "det_zero_degenerate";
  c.kernel_depends = true;
  c.status = ClaimStatus::refuted;
  c.guarantee = Claim::Guarantee{"...", ClaimStatus::holds, "0 outside the band", ""};
  EXPECT_FALSE(breaks_guarantee(c));
  c.guarantee->status = ClaimStatus::refuted;
  EXPECT_TRUE(breaks_guarantee(c));
  c.kernel_depends = false;
  EXPECT_FALSE(breaks_guarantee(c));
  // Without a guarantee form the claim itself is what the guarantee needs.
  Claim plain;
  plain.id = "sign_conservative";
  plain.kernel_depends = true;
  plain.status = ClaimStatus::refuted;
  EXPECT_TRUE(breaks_guarantee(plain));
  plain.status = ClaimStatus::holds;
  EXPECT_FALSE(breaks_guarantee(plain));
}

TEST_F(VerifyGuarantee, PairClaimsAreTheSameWhateverTheThreadCount) {
  PairClaimsConfig cfg;
  cfg.cases = 1500;
  cfg.seed = 5;
  std::vector<json> ledgers;
  std::vector<fs::path> outs;
  for (unsigned threads : {1u, 2u, 3u}) {
    cfg.threads = threads;
    cfg.out = dir("threads" + std::to_string(threads));
    outs.push_back(cfg.out);
    ledgers.push_back(ledger_of(check_pair_claims(cfg)));
  }
  EXPECT_EQ(ledgers[0], ledgers[1]);
  EXPECT_EQ(ledgers[0], ledgers[2]);
  // The evidence and counterexample files too, byte for byte.
  for (const auto& e : fs::recursive_directory_iterator(outs[0])) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), outs[0]);
    for (std::size_t k = 1; k < outs.size(); ++k) {
      ASSERT_TRUE(fs::exists(outs[k] / rel)) << rel;
      std::ifstream a(e.path()), b(outs[k] / rel);
      EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}))
          << rel;
    }
  }
}

// The integer shear check against Boost.Multiprecision rationals (the reference the ledger
// used before): the same decisions on every input, the same ratio to 1e-12.
TEST(ExactShear, AgreesWithRationalsOnEveryFloatClass) {
  using Q = boost::multiprecision::mpq_rational;
  const auto tiny = [](const Q& q) { return q != 0 && abs(q) < Q(0x1p-126); };
  Rng r = case_rng(7, "exact_shear", 0);
  const auto any_float = [&]() -> float {
    switch (r.integer(0, 3)) {
      case 0: return float(r.uniform(-4, 4));
      case 1: return float(std::ldexp(r.uniform(-1, 1), int(r.integer(-149, -120))));  // subnormal or near it
      case 2: return float(std::ldexp(r.uniform(-1, 1), int(r.integer(-60, 100))));
      default: return std::bit_cast<float>(std::uint32_t(r.next()) & 0xfeffffffu);  // any pattern (finite below)
    }
  };
  std::size_t violated = 0, underflow = 0, checked = 0;
  for (int i = 0; i < 40000; ++i) {
    const float x = any_float(), px = any_float(), z = any_float(), pz = any_float(), dx = any_float(), dz = any_float();
    if (!std::isfinite(x) || !std::isfinite(px) || !std::isfinite(z) || !std::isfinite(pz) || !std::isfinite(dx) ||
        !std::isfinite(dz) || dz == 0)
      continue;
    const Q xp = Q(double(x)) - Q(double(px)), zp = Q(double(z)) - Q(double(pz));
    const Q prod = (Q(double(dx)) / Q(double(dz))) * zp, exact = xp - prod;
    // The computed value: the exact one rounded, then moved by 0 to 40 ulps (some beyond the bound).
    float computed = float(double(exact));
    for (int k = int(r.integer(0, 40)); k > 0; --k) computed = std::nextafter(computed, r.coin() ? INFINITY : -INFINITY);
    if (!std::isfinite(computed)) continue;
    const Q err = abs(Q(double(computed)) - exact), bound = Q(5) * Q(0x1p-24) * (abs(xp) + abs(zp));
    const bool want_violated = bound == 0 ? err != 0 : err > bound;
    const bool want_underflow = tiny(xp) || tiny(zp) || tiny(prod) || tiny(Q(double(computed))) || tiny(exact);
    const ShearCheck got = check_shear_coordinate(computed, x, px, z, pz, dx, dz);
    ASSERT_EQ(got.violated, want_violated) << i;
    ASSERT_EQ(got.underflow, want_underflow) << i;
    if (bound != 0) {
      const double want_ratio = double(err / bound);
      EXPECT_NEAR(got.ratio, want_ratio, 1e-12 * std::max(1.0, want_ratio)) << i;
    }
    ++checked;
    violated += want_violated;
    underflow += want_underflow;
    // The products, as the fallback premise check uses them.
    ASSERT_EQ(float_product_exact_in_double(x, dz), Q(double(x) * double(dz)) == Q(double(x)) * Q(double(dz))) << i;
  }
  // Every branch was exercised.
  EXPECT_GT(checked, 30000u);
  EXPECT_GT(violated, 100u);
  EXPECT_GT(underflow, 100u);
  EXPECT_LT(violated, checked);
}

}  // namespace
}  // namespace wtcheck
