// `random`: one uniform triangle in [-1, 1]^3 and a ray from a uniform origin in
// [-4, 4]^3 towards a uniform point of [-1, 1]^3, so that a fair share of rays
// meet the triangle. The baseline every kernel should pass.
#include "generators/families.h"
#include "generators/generator.h"
#include "generators/rng.h"

namespace wtcheck {

void make_random(std::uint64_t seed, std::uint64_t index, Case& c) {
  Rng rng = case_rng(seed, "random", index);
  auto point = [&](double r) {
    return Vec3f(float(rng.uniform(-r, r)), float(rng.uniform(-r, r)), float(rng.uniform(-r, r)));
  };
  reset_case(c, "random", seed, index);
  Triangle t;
  for (int v = 0; v < 3; ++v) t[v] = point(1.0);
  c.triangles.push_back(t);
  c.ray.org = point(4.0);
  const Vec3f target = point(1.0);
  c.ray.dir = target - c.ray.org;
  if (c.ray.dir == Vec3f()) c.ray.dir = Vec3f(0.0f, 0.0f, 1.0f);
}

}  // namespace wtcheck
