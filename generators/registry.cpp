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
