// Users' ray casters through the tracer ABI (include/wtcheck/tracer.h): shared objects
// loaded with `--tracer PATH.so`, registered as tracer:NAME, each built over a scene's
// indexed mesh into a SceneTracer whose rows are tracer:NAME+native.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometry/indexed_mesh.h"
#include "scene/tracer.h"

struct wtcheck_tracer;

namespace wtcheck {

inline constexpr const char* kTracerPrefix = "tracer:";
inline constexpr const char* kNativeTraversal = "native";

struct TracerPlugin {
  std::string name;     // tracer:NAME
  std::string path;     // the shared object
  std::string library;  // what it says it wraps (may be empty)
  const wtcheck_tracer* table = nullptr;
};

// Loads the shared object and registers its tracer. A file that does not load, a missing
// `wtcheck_tracer_v1`, a wrong ABI version, a missing function, a bad or taken name is an
// InputError naming the file and the field (exit 2).
const TracerPlugin& load_tracer_plugin(const std::string& path);
// The registered tracers, in loading order; nullptr when `name` is not one of them.
const std::vector<const TracerPlugin*>& tracer_plugins();
const TracerPlugin* find_tracer_plugin(const std::string& name);

// Builds the tracer's scene over `mesh` (which must outlive the result). A NULL from its
// `build` is an InputError naming the file, `build` and the tracer's message.
std::unique_ptr<SceneTracer> make_abi_tracer(const TracerPlugin& plugin, const IndexedMesh& mesh);

}  // namespace wtcheck
