// The generator families (one per file), registered in registry.cpp.
#pragma once

#include <cstdint>

#include "geometry/case.h"

namespace wtcheck {

Case make_random(std::uint64_t seed, std::uint64_t index);
Case make_edge_aimed(std::uint64_t seed, std::uint64_t index);

}  // namespace wtcheck
