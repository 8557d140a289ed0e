// Case generators: each makes case `index` of a campaign with seed `seed`
// deterministically from its own per-case RNG.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "geometry/case.h"

namespace wtcheck {

struct GeneratorInfo {
  std::string_view name;
  std::string_view description;
  // Overwrites `out` with case `index`, reusing its storage.
  void (*fill)(std::uint64_t seed, std::uint64_t index, Case& out);

  Case make(std::uint64_t seed, std::uint64_t index) const {
    Case c;
    fill(seed, index, c);
    return c;
  }
};

// Resets `c` to an empty case of `generator` (ray with the default range).
inline void reset_case(Case& c, std::string_view generator, std::uint64_t seed, std::uint64_t index) {
  c.ray = Ray{};
  c.triangles.clear();
  c.topology = Topology::single;
  c.generator = generator;
  c.seed = seed;
  c.index = index;
}

std::span<const GeneratorInfo> all_generators();
const GeneratorInfo* find_generator(std::string_view name);
std::string generator_names();

}  // namespace wtcheck
