// Claims checked on whole scenes through our BVH:
//  conservative_traversal (Appendix B): no box on the path to a triangle the kernel hits
//    is culled by the conservative slab test (culled_hits also counted for standard
//    and ize);
//  table2_zero_leaks (Sec. 4): watertight + conservative never leaks from inside the
//    paper's spheres;
//  fallback_rate_scenes (Sec. 3.2) and conservative_cost (Sec. 4): measured.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "verify/claims.h"

namespace wtcheck {

struct SceneClaimsConfig {
  std::uint64_t rays = 20000;  // per scene and ray kind for the traversal check
  std::uint64_t leak_rays = 1000000;  // per sphere for Table 2
  std::uint64_t seed = 1;
  unsigned threads = 1;
  std::filesystem::path out;
};

std::vector<Claim> check_scene_claims(const SceneClaimsConfig& cfg);

}  // namespace wtcheck
