// The generator families (one per file), registered in registry.cpp.
#pragma once

#include <cstdint>

#include "geometry/case.h"

namespace wtcheck {

void make_random(std::uint64_t seed, std::uint64_t index, Case& out);
void make_edge_aimed(std::uint64_t seed, std::uint64_t index, Case& out);

}  // namespace wtcheck
