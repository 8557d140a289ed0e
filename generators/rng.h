// A small, portable per-case RNG: case i of generator g under campaign seed s
// always draws the same numbers, on every platform and thread count.
#pragma once

#include <cstdint>
#include <string_view>

namespace wtcheck {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  // SplitMix64.
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double unit() { return double(next() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  // Uniform integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    return lo + std::int64_t(next() % std::uint64_t(hi - lo + 1));
  }
  bool coin() { return (next() & 1u) != 0; }

 private:
  std::uint64_t state_;
};

inline std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

// The RNG of one case: seeded from (campaign seed, generator name, case index).
inline Rng case_rng(std::uint64_t seed, std::string_view generator, std::uint64_t index) {
  Rng mix(seed ^ fnv1a(generator));
  const std::uint64_t a = mix.next();
  Rng mix2(a ^ (index * 0xd1b54a32d192ed03ull));
  return Rng(mix2.next());
}

}  // namespace wtcheck
