// The hit-point error bound (docs/hit_point.md) checked exactly on every generator and on
// scene rays, with its negative control; the spawn policies' arithmetic and their parsing.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "io/input_error.h"
#include "kernels/hit_point.h"
#include "kernels/registry.h"
#include "oracle/secondary.h"
#include "scene/spawn.h"
#include "verify/hit_point_claims.h"

namespace wtcheck {
namespace {

TEST(HitPointBound, HoldsExactlyOnEveryHitAndTheControlWithoutTheTTermFails) {
  const auto stage = std::filesystem::temp_directory_path() / "wtcheck_hit_point_test";
  std::filesystem::remove_all(stage);
  const std::vector<Claim> claims = check_hit_point_claims(300, 300, 7, 2, stage);
  ASSERT_EQ(claims.size(), 9u);  // every built-in kernel
  for (const Claim& c : claims) {
    SCOPED_TRACE(c.id);
    EXPECT_GT(c.data.at("hits").get<std::uint64_t>(), 1000u);
    EXPECT_EQ(c.data.at("violations").get<std::uint64_t>(), 0u) << c.result;
    // The check can fail: the halved box misses p* on some hits, and so does the box without
    // t's error wherever t is computed in float.
    EXPECT_GT(c.data.at("half_box_violations").get<std::uint64_t>(), 0u) << c.result;
    if (c.id != "hit_point_bound/moller_trumbore_double") {
      EXPECT_GT(c.data.at("control_violations").get<std::uint64_t>(), 0u) << c.result;
    }
    EXPECT_LE(c.data.at("max_ratio").get<double>(), 1.0);
    EXPECT_GT(c.data.at("max_ratio").get<double>(), 0.0);
    EXPECT_EQ(to_string(c.status), "holds");
  }
  std::filesystem::remove_all(stage);
}

TEST(HitPointBound, TheExactCheckSeesAnErrorOfOneUlp) {
  // A ray along z onto the plane z = 1: p* = (0.25, 0.25, 1) exactly.
  const Ray ray{Vec3f(0.25f, 0.25f, 0.0f), Vec3f(0, 0, 1), 0.0f, INFINITY};
  const Triangle tri{Vec3f(0, 0, 1), Vec3f(1, 0, 1), Vec3f(0, 1, 1)};
  const auto exact = oracle::check_hit_point(ray, tri, Vec3f(0.25f, 0.25f, 1.0f), Vec3d(0, 0, 0));
  ASSERT_TRUE(exact);
  EXPECT_TRUE(exact->inside);
  const float up = std::nextafter(1.0f, 2.0f);
  const auto off = oracle::check_hit_point(ray, tri, Vec3f(0.25f, 0.25f, up), Vec3d(0, 0, 0x1p-24));
  ASSERT_TRUE(off);
  EXPECT_FALSE(off->inside);  // the error is 2^-23
  EXPECT_DOUBLE_EQ(off->ratio, 2.0);
  const auto wide = oracle::check_hit_point(ray, tri, Vec3f(0.25f, 0.25f, up), Vec3d(0, 0, 0x1p-23));
  EXPECT_TRUE(wide->inside);
  // The watertight kernel's box holds p* for its own t here, and is not empty.
  const auto box = find_kernel("watertight")->hit_point_bound(ray, tri, 1.0f);
  ASSERT_TRUE(box);
  EXPECT_GT((*box)[2], 0.0);
}

TEST(SpawnPolicy, ParsesEveryPolicyAndRefusesBadOnesNamingTheField) {
  EXPECT_EQ(parse_spawn_policy("none", "f", "p").kind, SpawnPolicy::Kind::none);
  EXPECT_EQ(parse_spawn_policy("tmin:1e-4", "f", "p").x, 1e-4);
  EXPECT_EQ(parse_spawn_policy("tmin_scaled:0", "f", "p").kind, SpawnPolicy::Kind::tmin_scaled);
  EXPECT_EQ(parse_spawn_policy("normal_bound", "f", "p").kind, SpawnPolicy::Kind::normal_bound);
  EXPECT_EQ(parse_spawn_policy("ulps:256", "f", "p").n, 256u);
  for (const char* bad : {"nonee", "tmin", "tmin:", "tmin:-1", "tmin:inf", "tmin:nan", "tmin:1e-4x", "ulps:-3", "ulps:2.5",
                          "ulps:", "normal_bound:2", "tmin_scaled:1e999"}) {
    try {
      parse_spawn_policy(bad, "scene.json", "effects[0].policies[1]");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("effects[0].policies[1]"), std::string::npos) << e.what();
    }
  }
}

TEST(SpawnPolicy, EachPolicyMovesTheOriginOrTheRangeAsDocumented) {
  const SpawnInput in{Vec3f(1000.0f, 0.5f, 0.0f), Vec3f(0, 0, 1), Vec3f(0, 0.6f, 0.8f), Vec3d(1e-3, 1e-3, 1e-3)};
  const Ray none = *spawn_ray(parse_spawn_policy("none", "f", "p"), in);
  EXPECT_EQ(none.org, in.p);
  EXPECT_EQ(none.tnear, 0.0f);
  EXPECT_EQ(spawn_ray(parse_spawn_policy("tmin:0.5", "f", "p"), in)->tnear, 0.5f);
  EXPECT_EQ(spawn_ray(parse_spawn_policy("tmin_scaled:1e-3", "f", "p"), in)->tnear, float(1e-3 * 1001.0));
  // normal_bound: sum |n_k| delta_k = 1e-3 along +z (the side the direction leaves into),
  // then one float further.
  const Ray nb = *spawn_ray(parse_spawn_policy("normal_bound", "f", "p"), in);
  EXPECT_EQ(nb.org[0], 1000.0f);
  EXPECT_GT(nb.org[2], float(1e-3));
  EXPECT_EQ(nb.org[2], std::nextafter(0.0f + float(1e-3), 1.0f));
  // ... and nothing without the kernel's bound.
  SpawnInput unbounded = in;
  unbounded.bound.reset();
  EXPECT_FALSE(spawn_ray(parse_spawn_policy("normal_bound", "f", "p"), unbounded));
  // ulps: z is small (|z| < 1/32): moved by n_z / 65536; x and y have n = 0: unmoved.
  const Ray u = *spawn_ray(parse_spawn_policy("ulps:256", "f", "p"), in);
  EXPECT_EQ(u.org[0], 1000.0f);
  EXPECT_EQ(u.org[1], 0.5f);
  EXPECT_EQ(u.org[2], 1.0f / 65536.0f);
  // A direction into the other side flips the offsets.
  SpawnInput down = in;
  down.dir = Vec3f(0, 0.6f, -0.8f);
  EXPECT_LT(spawn_ray(parse_spawn_policy("normal_bound", "f", "p"), down)->org[2], 0.0f);
  // Integer ulps on a large coordinate: 256 units of 2^-14 at 1000 along x.
  SpawnInput side = in;
  side.normal = Vec3f(1, 0, 0);
  side.dir = Vec3f(1, 0, 0);
  EXPECT_EQ(spawn_ray(parse_spawn_policy("ulps:256", "f", "p"), side)->org[0], 1000.0f + 256 * 0x1p-14f);
}

}  // namespace
}  // namespace wtcheck
