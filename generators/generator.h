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
  Case (*make)(std::uint64_t seed, std::uint64_t index);
};

std::span<const GeneratorInfo> all_generators();
const GeneratorInfo* find_generator(std::string_view name);
std::string generator_names();

}  // namespace wtcheck
