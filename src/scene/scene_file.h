// Scene files, "wtcheck-scene/1" (docs/scenes.md): the geometry (a procedural sphere or
// a mesh file, then scale and shift), the kernels and traversals, and the effects to
// simulate. Errors name the file and the field (InputError).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/indexed_mesh.h"
#include "scene/effects.h"

namespace wtcheck {

inline constexpr const char* kSceneFormat = "wtcheck-scene/1";
// The most triangles a scene may have (procedural or from a file): a scene takes about
// 400 bytes per triangle with every kernel and Embree, so about 6.4 GB here; the paper's
// largest sphere has 4M.
inline constexpr std::uint64_t kMaxSceneTriangles = 16'000'000;

struct GeometrySpec {
  std::string mesh = "uv_sphere";  // uv_sphere, icosphere, needle_sphere or file
  std::uint64_t triangles = 40000;  // procedural: about this many
  double radius = 1.0;
  Vec3d center{0, 0, 0};
  std::filesystem::path path;  // file: OBJ, PLY or OFF (relative to the scene file)
  double scale = 1.0;          // every vertex: v * scale + shift, rounded to float once
  Vec3d shift{0, 0, 0};
};

struct OriginSpec {
  enum class Kind { center, point, random } kind = Kind::center;
  Vec3d point{0, 0, 0};      // Kind::point, in the geometry's own coordinates
  std::uint32_t count = 8;   // Kind::random: interior points, found by exact parity
};

struct EffectSpec {
  EffectKind kind = EffectKind::interior_visibility;
  std::uint64_t rays = 1'000'000;
  OriginSpec origin;       // interior effects
  std::size_t save = 8;    // failing rays saved per kernel and traversal
  // secondary_visibility: "policies" and "directions" (scene/secondary_effect.h's
  // kDefaultPolicies and kDefaultDirections when a scene does not say).
  std::vector<SpawnPolicy> policies;
  std::vector<SecondaryDirection> directions;
};

struct SceneSpec {
  std::string name;
  GeometrySpec geometry;
  std::vector<std::string> kernels{"all"};     // registered kernels and scene kernels
  std::vector<std::string> traversals{"all"};  // standard, conservative, ize
  std::uint64_t seed = 1;
  std::vector<EffectSpec> effects;
  std::vector<std::string> gate;  // kernel+traversal pairs that must not leak
};

// Which kernel names a scene may list: registered kernels, the scene kernels (Embree),
// tracer:NAME and anything `also` accepts (the adapters, which live above this module).
using KernelNameCheck = std::function<bool(const std::string&)>;
SceneSpec load_scene_file(const std::filesystem::path& path, const KernelNameCheck& also = {});
SceneSpec scene_from_json(const nlohmann::json& j, const std::string& source, const std::filesystem::path& base,
                          const KernelNameCheck& also = {});

// A scene file's "geometry" object, read alone (a saved scene case records one): errors
// name `source` and `field`; a relative path is taken from `base`.
GeometrySpec geometry_from_json(const nlohmann::json& j, const std::string& source, const std::string& field,
                                const std::filesystem::path& base);
// The geometry as a scene file writes it: numbers as C99 hex floats, a file's path absolute.
nlohmann::json geometry_to_json(const GeometrySpec& g);

// The transformed mesh, premise-checked when it comes from a file (a file mesh must be
// closed for a leak count to mean anything). `source` names the scene file in errors.
IndexedMesh load_geometry(const GeometrySpec& g, const std::string& source, std::string& description);

// The geometry's point mapped like its vertices (interior points given by the user).
Vec3d place_point(const GeometrySpec& g, const Vec3d& p);

}  // namespace wtcheck
