// The claim `exact_sign_filter`: the oracle's determinant filter on every generator's
// determinants against exact rationals, with a negative control that must fail.
#include <gtest/gtest.h>

#include "generators/generator.h"
#include "verify/filter_claims.h"

namespace wtcheck {
namespace {

TEST(SignFilterClaim, HoldsOnEveryGeneratorAndItsControlFails) {
  const Claim c = check_sign_filter_claim(200, 1);
  EXPECT_EQ(c.id, "exact_sign_filter");
  EXPECT_EQ(to_string(c.status), "holds") << c.result;
  EXPECT_EQ(c.data.at("wrong").get<std::uint64_t>(), 0u) << c.result;
  // The filter decides most determinants, and leaves every exactly zero one.
  const auto determinants = c.data.at("determinants").get<std::uint64_t>();
  const auto answered = c.data.at("answered").get<std::uint64_t>();
  EXPECT_GT(answered, determinants / 2) << c.result;
  EXPECT_LE(answered + c.data.at("exact_zero").get<std::uint64_t>(), determinants) << c.result;
  // The sign of the double value alone is wrong somewhere: the comparison can fail.
  EXPECT_GT(c.data.at("control_wrong").get<std::uint64_t>(), 0u) << c.result;
  const double ratio = c.data.at("max_ratio").get<double>();
  EXPECT_GT(ratio, 0.0);
  EXPECT_LT(ratio, 1.0);
  EXPECT_EQ(c.data.at("per_generator").size(), all_generators().size());
}

}  // namespace
}  // namespace wtcheck
