#include "verify/rounding_claims.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include <fmt/format.h>

namespace wtcheck {
namespace {

// Per class of positive finite float: how many, and how many are not moved strictly up
// (by Up) or strictly down (by Dn), and the first such value of each.
struct ClassCounts {
  std::uint64_t values = 0, not_up = 0, not_down = 0;
  std::uint32_t first_not_up = 0, first_not_down = 0;
};

enum FloatClass { kZero, kSubnormal, kNormal, kClasses };

FloatClass class_of(std::uint32_t bits) {
  const std::uint32_t e = (bits >> 23) & 0xffu;
  if (e == 0) return (bits & 0x7fffffu) ? kSubnormal : kZero;
  return kNormal;
}

}  // namespace

Claim check_rounding_claim(unsigned threads) {
  // The paper's constants, as the conservative traversal uses them (src/bvh/traversal.cpp).
  const float p = 1.0f + 0x1p-23f, m = 1.0f - 0x1p-23f;
  const unsigned nt = std::max(1u, threads);
  std::vector<std::array<ClassCounts, kClasses>> per(nt);
  // Every non-negative finite float: bit patterns 0 .. 0x7f7fffff (the sign is symmetric:
  // up(a) for a < 0 is a * m, the same magnitude computation).
  const std::uint32_t last = 0x7f7fffffu;
  auto worker = [&](unsigned t) {
    for (std::uint64_t b = t; b <= last; b += nt) {
      const std::uint32_t bits = std::uint32_t(b);
      const float a = std::bit_cast<float>(bits);
      ClassCounts& c = per[t][class_of(bits)];
      ++c.values;
      if (!(a * p > a) && !c.not_up++) c.first_not_up = bits;
      if (!(a * m < a) && !c.not_down++) c.first_not_down = bits;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < nt; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  std::array<ClassCounts, kClasses> tot{};
  for (unsigned t = 0; t < nt; ++t)
    for (int k = 0; k < kClasses; ++k) {
      ClassCounts& c = tot[k];
      const ClassCounts& o = per[t][k];
      if (o.not_up && (!c.not_up || o.first_not_up < c.first_not_up)) c.first_not_up = o.first_not_up;
      if (o.not_down && (!c.not_down || o.first_not_down < c.first_not_down)) c.first_not_down = o.first_not_down;
      c.values += o.values, c.not_up += o.not_up, c.not_down += o.not_down;
    }
  Claim c;
  c.id = "rounding_workaround";
  c.section = "3.3 / Appendix B";
  c.claim = "Multiplying a positive float by 1 + 2^-23 rounds it up by at least one ulp, and by 1 - 2^-23 rounds it "
            "down, so Up/Dn and up/dn bound computed values without changing the rounding mode.";
  c.method = "bounded exhaustive search: every non-negative finite float (2^31 - 2^23 bit patterns), in the build's "
             "default rounding mode";
  const char* names[kClasses] = {"zero", "subnormal", "normal"};
  nlohmann::json data = nlohmann::json::object();
  for (int k = 0; k < kClasses; ++k)
    data[names[k]] = {{"values", tot[k].values},
                      {"not_rounded_up", tot[k].not_up},
                      {"not_rounded_down", tot[k].not_down},
                      {"first_not_rounded_up", tot[k].not_up ? fmt::format("{:a}", double(std::bit_cast<float>(tot[k].first_not_up))) : ""},
                      {"first_not_rounded_down", tot[k].not_down ? fmt::format("{:a}", double(std::bit_cast<float>(tot[k].first_not_down))) : ""}};
  c.data = data;
  const bool normal_ok = tot[kNormal].not_up == 0 && tot[kNormal].not_down == 0;
  c.status = normal_ok && tot[kSubnormal].not_up == 0 && tot[kSubnormal].not_down == 0 ? ClaimStatus::holds
                                                                                      : ClaimStatus::refuted;
  c.result = fmt::format(
      "normal floats: {} of {} not rounded up, {} not rounded down; subnormals: {} of {} not rounded up, {} not rounded "
      "down (the product a * 2^-23 is below half an ulp of a, so a * (1 +/- 2^-23) rounds back to a); zero stays zero. "
      "The workaround bounds only for normal numbers",
      tot[kNormal].not_up, tot[kNormal].values, tot[kNormal].not_down, tot[kSubnormal].not_up, tot[kSubnormal].values,
      tot[kSubnormal].not_down);
  c.kernel_depends = false;  // the traversal's bounds use it, the kernel does not
  return c;
}

}  // namespace wtcheck
