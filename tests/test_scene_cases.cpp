// What a saved scene case needs to rebuild its whole scene: the geometry in the scene
// file's own form (every procedural mesh rebuilt bit for bit from it), the mesh
// fingerprint, their rejections, and the one judge of a scene ray.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "geometry/fingerprint.h"
#include "io/case_io.h"
#include "io/input_error.h"
#include "scene/effects.h"
#include "scene/scene_file.h"

namespace wtcheck {
namespace {

using nlohmann::json;

GeometrySpec sphere(const char* mesh, double radius, const Vec3d& center, double scale, const Vec3d& shift) {
  GeometrySpec g;
  g.mesh = mesh;
  g.triangles = 500;
  g.radius = radius;
  g.center = center;
  g.scale = scale;
  g.shift = shift;
  return g;
}

TEST(SceneGeometry, WrittenAndReadBackMakesTheSameMeshBitForBit) {
  // Values that a decimal print of few digits would not round-trip.
  for (const GeometrySpec& g : {sphere("uv_sphere", 0.1, Vec3d(1.0 / 3, -2, 1e-7), 1.0, Vec3d(1000.1, 0, 0)),
                                sphere("icosphere", 0.5, Vec3d(16384, -4096, 3000), 3.0, Vec3d(0, 0, 0)),
                                sphere("needle_sphere", 1.0, Vec3d(3, -2, 1), 1.0 / 7, Vec3d(0.1, 0.2, 0.3))}) {
    SCOPED_TRACE(g.mesh);
    std::string d1, d2;
    const IndexedMesh a = load_geometry(g, "mem", d1);
    const json j = geometry_to_json(g);
    EXPECT_TRUE(j.at("radius").get<std::string>().rfind("0x", 0) == 0) << j.dump();  // C99 hex floats
    const GeometrySpec back = geometry_from_json(json::parse(j.dump()), "case.json", "scene.geometry", {});
    const IndexedMesh b = load_geometry(back, "mem", d2);
    EXPECT_EQ(mesh_fingerprint(a), mesh_fingerprint(b));
    EXPECT_EQ(a.vertices.size(), b.vertices.size());
    // The fingerprint sees one bit of one vertex.
    IndexedMesh c = b;
    c.vertices[7][1] = std::nextafter(c.vertices[7][1], INFINITY);
    EXPECT_NE(mesh_fingerprint(c), mesh_fingerprint(b));
  }
}

TEST(SceneGeometry, ABadRecordedGeometryNamesTheCaseAndTheField) {
  json j = geometry_to_json(sphere("uv_sphere", 1, Vec3d(0, 0, 0), 1, Vec3d(0, 0, 0)));
  j["mesh"] = "torus";
  try {
    geometry_from_json(j, "case.json", "scene.geometry", {});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("case.json: field 'scene.geometry.mesh'"), std::string::npos) << e.what();
  }
}

Case scene_case_with_geometry() {
  Case c;
  c.ray = Ray{Vec3f(0, 0, 0), Vec3f(1, 0, 0), 0.0f, INFINITY};
  c.triangles = {Triangle{{Vec3f(1, -1, -1), Vec3f(1, 1, -1), Vec3f(1, 0, 1)}}};
  c.topology = Topology::mesh_patch;
  SceneRecord s;
  s.scene = "Sphere";
  s.effect = "interior_visibility";
  s.kernel = "bullet";
  s.traversal = "native";
  s.finding = "leak";
  s.leaves = {CaseLeaf{Vec3f(1, -1, -1), Vec3f(1, 1, 1), 0, 1}};
  s.geometry = geometry_to_json(sphere("uv_sphere", 1, Vec3d(0, 0, 0), 1, Vec3d(0, 0, 0))).dump();
  s.mesh_hash = "0123456789abcdef";
  c.scene = s;
  return c;
}

TEST(SceneGeometry, CaseFilesCarryGeometryAndFingerprintAndRefuseBadOnes) {
  const Case c = scene_case_with_geometry();
  const json j = case_to_json(c);
  ASSERT_TRUE(j.at("scene").at("geometry").is_object());
  const Case back = case_from_json(json::parse(j.dump()), "mem.json");
  EXPECT_EQ(back.scene->geometry, c.scene->geometry);
  EXPECT_EQ(back.scene->mesh_hash, c.scene->mesh_hash);
  EXPECT_EQ(case_to_json(back), j);
  const auto rejected = [&](json bad, const std::string& field) {
    try {
      case_from_json(json::parse(bad.dump()), "bad.json");
      ADD_FAILURE() << field << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.json: field '" + field + "'"), std::string::npos) << e.what();
    }
  };
  json bad = j;
  bad["scene"]["geometry"] = "uv_sphere";
  rejected(bad, "scene.geometry");
  bad = j;
  bad["scene"]["mesh_hash"] = "0123";
  rejected(bad, "scene.mesh_hash");
  bad = j;
  bad["scene"]["mesh_hash"] = "0123456789ABCDEF";
  rejected(bad, "scene.mesh_hash");
  bad = j;
  bad["scene"].erase("mesh_hash");
  rejected(bad, "scene.mesh_hash");
  bad = j;
  bad["scene"].erase("geometry");
  rejected(bad, "scene.mesh_hash");
  // A case without either (saved before geometry was recorded) still loads.
  bad["scene"].erase("mesh_hash");
  EXPECT_TRUE(case_from_json(json::parse(bad.dump()), "old.json").scene->geometry.empty());
}

// The judge: the same answers the effects count, for each effect and cull mode.
TEST(JudgeRay, LeaksFalseHitsAndWrongClosestByEffect) {
  RayAnalysis a;
  oracle::PairResult hit;  // a robust interior hit on candidate 0
  hit.category = oracle::Category::interior;
  hit.facing = 1;
  hit.facing_robust = true;
  hit.t = 2.0f;
  oracle::PairResult miss;  // a robust miss on candidate 1
  miss.category = oracle::Category::outside;
  for (int k = 0; k < 3; ++k) hit.edge_robust[k] = oracle::RobustSign::positive, miss.edge_robust[k] = oracle::RobustSign::negative;
  hit.range_robust = miss.range_robust = true;
  a.triangles = {0, 1};
  a.results = {hit, miss};
  a.closest_t = 2.0f;
  EXPECT_STREQ(judge_ray(EffectKind::interior_visibility, nullptr, std::nullopt, false), "leak");
  EXPECT_EQ(judge_ray(EffectKind::interior_visibility, nullptr, 5u, false), nullptr);
  EXPECT_THROW(judge_ray(EffectKind::interior_visibility, nullptr, std::nullopt, true), std::invalid_argument);
  EXPECT_STREQ(judge_ray(EffectKind::exact_closest_hit, &a, std::nullopt, false), "leak");
  EXPECT_EQ(judge_ray(EffectKind::exact_closest_hit, &a, 0u, false), nullptr);
  EXPECT_STREQ(judge_ray(EffectKind::exact_closest_hit, &a, 1u, false), "wrong_closest");
  EXPECT_STREQ(judge_ray(EffectKind::grazing_visibility, &a, std::nullopt, false), "leak");
  EXPECT_EQ(judge_ray(EffectKind::grazing_visibility, &a, 0u, false), nullptr);
  RayAnalysis none = a;  // every candidate a robust miss
  none.results = {miss, miss};
  none.closest_t.reset();
  RayObligation ob;
  EXPECT_STREQ(judge_ray(EffectKind::grazing_visibility, &none, 0u, false, &ob), "false_hit");
  EXPECT_TRUE(ob.must_miss);
  EXPECT_FALSE(ob.must_hit);
  EXPECT_EQ(judge_ray(EffectKind::grazing_visibility, &none, std::nullopt, false), nullptr);
}

}  // namespace
}  // namespace wtcheck
