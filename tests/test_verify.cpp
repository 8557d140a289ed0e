// The verifier: the exact sign function against Boost rationals, the sign checks on
// instrumented kernels (and that they catch a wrong sign), sign_violations in campaigns,
// and `wtcheck verify`'s ledger.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>

#include <unistd.h>

#include <boost/multiprecision/gmp.hpp>
#include <nlohmann/json.hpp>

#include "campaign/campaign.h"
#include "cli_fixture.h"
#include "generators/generator.h"
#include "generators/rng.h"
#include "kernels/registry.h"
#include "oracle/oracle.h"
#include "judge/exact_sign.h"
#include "judge/sign_checks.h"

namespace wtcheck {
namespace {

using Q = boost::multiprecision::mpq_rational;

int mpq_sign(float a, float b, float c, float d) {
  const Q v = Q(double(a)) * Q(double(b)) - Q(double(c)) * Q(double(d));
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

float random_float(Rng& r) {
  switch (r.integer(0, 3)) {
    case 0: return std::bit_cast<float>(std::uint32_t(r.next()) & 0x807fffffu);  // subnormal or zero
    case 1: return float(r.uniform(-4, 4));
    case 2: return std::ldexp(float(r.uniform(-1, 1)), int(r.integer(-140, 120)));
    default: {
      const float f = std::bit_cast<float>(std::uint32_t(r.next()));
      return std::isfinite(f) ? f : 1.0f;
    }
  }
}

TEST(ExactSign, AgreesWithRationalsOnEveryFloatClass) {
  Rng r(12345);
  int ties = 0;
  for (int i = 0; i < 200000; ++i) {
    float a = random_float(r), b = random_float(r), c = random_float(r), d = random_float(r);
    if (i % 7 == 0) c = b, d = a;  // exact ties
    if (i % 11 == 0) c = -a, d = b;
    const auto s = exact_sign_of_difference_of_products(a, b, c, d);
    ASSERT_TRUE(s.has_value());
    ties += *s == 0;
    ASSERT_EQ(*s, mpq_sign(a, b, c, d)) << std::hexfloat << a << " " << b << " " << c << " " << d;
  }
  EXPECT_GT(ties, 1000);
}

TEST(ExactSign, RefusesInfinityAndNaN) {
  EXPECT_FALSE(exact_sign_of_difference_of_products(INFINITY, 1, 1, 1).has_value());
  EXPECT_FALSE(exact_sign_of_difference_of_products(1, 1, NAN, 1).has_value());
}

TEST(SignChecks, CatchAWrongSignAndAMissingNegation) {
  EdgeSample s;
  s.Ax = 1, s.Ay = 0, s.Bx = 0, s.By = 1, s.Cx = -1, s.Cy = -1;
  // Exact: U = Cx By - Cy Bx = -1, V = Ax Cy - Ay Cx = -1, W = Bx Ay - By Ax = -1.
  s.U0 = s.U = -1, s.V0 = s.V = -1, s.W0 = s.W = -1;
  SignViolations ok;
  check_edge_signs(s, ok);
  EXPECT_EQ(ok.total(), 0u);
  s.V0 = s.V = 1;  // a wrong sign must be counted
  SignViolations bad;
  check_edge_signs(s, bad);
  EXPECT_EQ(bad.conservative, 1u);

  // Two triangles sharing the edge p -> q in opposite directions: values must negate.
  const Vec3f p(0, 0, 0), q(1, 0, 0);
  const Triangle t1{{Vec3f(0, 1, 0), p, q}}, t2{{Vec3f(0, -1, 0), q, p}};
  std::vector<EdgeSample> e(2);
  e[0].U0 = e[0].U = 0.5f;  // edge opposite vertex 0: p -> q
  e[1].U0 = e[1].U = -0.5f;
  SignViolations neg;
  check_anticommutativity(std::vector<Triangle>{t1, t2}, e, neg);
  EXPECT_EQ(neg.total(), 0u);
  e[1].U0 = e[1].U = 0.25f;
  SignViolations broken;
  check_anticommutativity(std::vector<Triangle>{t1, t2}, e, broken);
  EXPECT_EQ(broken.anticommutative, 1u);
  EXPECT_EQ(broken.shared_sign_mismatch, 1u);
}

TEST(SignChecks, TheInstrumentedStageIsTheKernelsOwn) {
  // The probe's U, V, W decide exactly as the kernel: a hit iff signs agree and det != 0.
  const KernelInfo& wt = *find_kernel("watertight");
  const GeneratorInfo& g = *find_generator("edge_aimed");
  int hits = 0;
  for (std::uint64_t i = 0; i < 3000; ++i) {
    const Case c = g.make(7, i);
    std::vector<std::optional<KernelHit>> h(c.triangles.size());
    KernelStats ks;
    wt.impl->intersect(c.ray, c.triangles, h, ks);
    for (std::size_t t = 0; t < c.triangles.size(); ++t) {
      const EdgeSample e = wt.edges(c.ray, c.triangles[t]);
      const bool neg = e.U < 0 || e.V < 0 || e.W < 0, pos = e.U > 0 || e.V > 0 || e.W > 0;
      if (h[t]) {
        ++hits;
        EXPECT_FALSE(neg && pos);
        EXPECT_NE(e.U + e.V + e.W, 0.0f);
      }
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(Campaign, WatertightHasNoSignViolationsOnAnyGenerator) {
  CampaignConfig cfg;
  cfg.cases = 1000;
  cfg.seed = 3;
  cfg.threads = 2;
  cfg.kernels = {find_kernel("watertight"), find_kernel("watertight_nofallback"), find_kernel("moller_trumbore")};
  for (const GeneratorInfo& g : all_generators()) cfg.generators.push_back(&g);
  cfg.shrink = false;
  const auto out = std::filesystem::temp_directory_path() / ("wtcheck_sign_campaign_" + std::to_string(::getpid()));
  const CampaignResult r = run_campaign(cfg, out);
  std::filesystem::remove_all(out);
  for (const ResultRow& row : r.rows) {
    if (row.kernel == "moller_trumbore") {
      EXPECT_EQ(row.counts.sign_checked_pairs, 0u);  // not instrumented
      continue;
    }
    EXPECT_EQ(row.counts.sign_checked_pairs, row.counts.pairs) << row.kernel << " " << row.generator;
    EXPECT_EQ(row.counts.sign_violations(), 0u) << row.kernel << " " << row.generator;
  }
}

TEST(Oracle, IntervalEnclosuresContainTheTrueValues) {
  const oracle::IntervalSelfCheck c = oracle::interval_self_check();
  EXPECT_EQ(c.checked, 4);
  EXPECT_EQ(c.contained, c.checked) << c.detail;
}

class Verify : public testing::CliFixture {};

TEST_F(Verify, WritesALedgerWithEveryClaimAndItsEvidence) {
  const auto r = run({"verify", "--cases", "200", "--rays", "200", "--leak-rays", "20000", "--threads", "2", "--out", "v"});
  ASSERT_EQ(r.code, 0) << r.err;  // no claim the kernel depends on is refuted
  const auto j = nlohmann::json::parse(testing::read_file(dir() / "v" / "claims.json"));
  EXPECT_EQ(j["format"], "wtcheck-claims/1");
  std::set<std::string> ids;
  for (const auto& c : j["claims"]) {
    ids.insert(c["id"].get<std::string>());
    for (const char* key : {"id", "section", "claim", "method", "status", "evidence"}) EXPECT_TRUE(c.contains(key)) << key;
    const std::string status = c["status"];
    EXPECT_TRUE(status == "proved" || status == "holds" || status == "refuted" || status == "measured") << status;
    const auto& ev = c["evidence"];
    for (const auto& e : ev.is_array() ? ev : nlohmann::json::array({ev}))
      EXPECT_TRUE(std::filesystem::exists(dir() / "v" / e.get<std::string>())) << e;
    if (status == "refuted") {
      ASSERT_TRUE(c["counterexample"].is_string() || c["data"].size() > 0) << c["id"];
    }
  }
  for (const char* id : {"sign_conservative", "anticommutativity", "fallback_exact", "det_zero_degenerate", "shear_bound",
                         "shear_range", "rounding_workaround", "conservative_traversal", "table2_zero_leaks",
                         "fallback_rate", "conservative_cost", "interval_enclosure", "exact_sign_filter",
                         "exhaustive_low_precision"})
    EXPECT_TRUE(ids.count(id)) << id;
  // Claim 5 is proved by Gappa (scripts/setup.sh installs it) and holds on every case.
  for (const auto& c : j["claims"])
    if (c["id"] == "shear_bound" || c["id"] == "exact_sign_filter") {
      EXPECT_EQ(c["status"], "proved") << c["id"] << ": " << c["method"];
    }
  EXPECT_TRUE(std::filesystem::exists(dir() / "v" / "claims.md"));
  EXPECT_FALSE(std::filesystem::exists(dir() / "v.partial"));
  // A refuted claim's counterexample replays.
  for (const auto& c : j["claims"])
    if (c["counterexample"].is_string()) {
      const auto rr = run({"replay", "v/" + c["counterexample"].get<std::string>()});
      EXPECT_EQ(rr.code, 0) << rr.err;
    }
}

TEST_F(Verify, BadFlagsExitTwoAndWriteNothing) {
  const auto r = run({"verify", "--cases", "0", "--out", "v"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--cases"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir() / "v"));
}

}  // namespace
}  // namespace wtcheck
