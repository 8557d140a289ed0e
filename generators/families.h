// The generator families (one per file), registered in registry.cpp.
#pragma once

#include <cstdint>

#include "geometry/case.h"

namespace wtcheck {

void make_random(std::uint64_t seed, std::uint64_t index, Case& out);
void make_edge_aimed(std::uint64_t seed, std::uint64_t index, Case& out);
void make_needles(std::uint64_t seed, std::uint64_t index, Case& out);
void make_tiny_far(std::uint64_t seed, std::uint64_t index, Case& out);
void make_fans(std::uint64_t seed, std::uint64_t index, Case& out);
void make_shared_edges(std::uint64_t seed, std::uint64_t index, Case& out);
void make_grazing(std::uint64_t seed, std::uint64_t index, Case& out);
void make_huge_near(std::uint64_t seed, std::uint64_t index, Case& out);
void make_large_offset(std::uint64_t seed, std::uint64_t index, Case& out);
void make_subnormal(std::uint64_t seed, std::uint64_t index, Case& out);
void make_vertex_exact(std::uint64_t seed, std::uint64_t index, Case& out);
void make_axis_ties(std::uint64_t seed, std::uint64_t index, Case& out);
void make_closed_small(std::uint64_t seed, std::uint64_t index, Case& out);

}  // namespace wtcheck
