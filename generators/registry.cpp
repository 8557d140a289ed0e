#include "generators/families.h"
#include "generators/generator.h"

namespace wtcheck {
namespace {

const GeneratorInfo kGenerators[] = {
    {"random", "uniform triangles in [-1,1]^3, rays from [-4,4]^3 aimed into the same cube",
     &make_random},
    {"edge_aimed", "two triangles sharing an edge, rays aimed at (exactly, or within rounding of) "
                   "points of the shared edge",
     &make_edge_aimed},
    {"needles", "two needle triangles sharing the long edge, aspect 1e3..1e8; rays at interior, "
                "long edges and exactly at tips", &make_needles},
    {"tiny_far", "tiny triangle pairs (1e-6..1e-2) 1e2..1e7 away; rays exactly at a vertex, inside, "
                 "and just beside (Sec. 3.2)", &make_tiny_far},
    {"fans", "3..64 triangles around a hub, planar, cone or folded; rays exactly at the hub, along "
             "spokes, inside", &make_fans},
    {"shared_edges", "two triangles sharing an edge, opening 0..180 degrees, both windings; rays at "
                     "edge points (exact or rounded)", &make_shared_edges},
    {"grazing", "rays at 1e-8..1e-2 rad to the plane hitting well inside (coordinate planes below "
                "1e-5 rad)", &make_grazing},
    {"huge_near", "a triangle 1e6 times larger than its distance to the ray origin", &make_huge_near},
    {"large_offset", "fans and edge pairs with the ray origin, shifted 1e3..1e7 (shifted spheres)",
     &make_large_offset},
    {"subnormal", "patches and rays at scales 2^-140..2^-110, near and below FLT_MIN", &make_subnormal},
    {"vertex_exact", "rays through exactly a float vertex of a fan or edge pair", &make_vertex_exact},
    {"axis_ties", "directions with zero and equal-magnitude components (dominant-axis ties)",
     &make_axis_ties},
    {"closed_small", "tetrahedron, octahedron, icospheres 1-3; rays from interior points must hit",
     &make_closed_small},
};

}  // namespace

std::span<const GeneratorInfo> all_generators() { return kGenerators; }

const GeneratorInfo* find_generator(std::string_view name) {
  for (const GeneratorInfo& g : kGenerators)
    if (g.name == name) return &g;
  return nullptr;
}

std::string generator_names() {
  std::string s;
  for (const GeneratorInfo& g : kGenerators) {
    if (!s.empty()) s += ", ";
    s += g.name;
  }
  return s;
}

}  // namespace wtcheck
