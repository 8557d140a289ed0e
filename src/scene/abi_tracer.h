// Users' ray casters, registered as tracer:NAME and built over a scene's indexed mesh into
// a SceneTracer whose rows are tracer:NAME+native: shared objects through the tracer ABI
// (include/wtcheck/tracer.h, `--tracer PATH.so`), and programs in any language through
// the process protocol (docs/tracer_protocol.md, `--tracer-cmd NAME=COMMAND`).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "geometry/indexed_mesh.h"
#include "scene/tracer.h"

struct wtcheck_tracer;

namespace wtcheck {

inline constexpr const char* kTracerPrefix = "tracer:";

struct TracerPlugin {
  std::string name;     // tracer:NAME
  std::string path;     // the shared object, or "--tracer-cmd NAME" for a program
  std::string library;  // what it says it wraps (may be empty; a program's comes with its hello)
  const wtcheck_tracer* table = nullptr;  // the ABI's table; null for a program
  std::string command;                    // the program's shell command
  double timeout_seconds = 30;            // a program's deadline per answer
};

// Loads the shared object and registers its tracer. A file that does not load, a missing
// `wtcheck_tracer_v1`, a wrong ABI version, a missing function, a bad or taken name is an
// InputError naming the file and the field (exit 2).
const TracerPlugin& load_tracer_plugin(const std::string& path);
// Registers `NAME=COMMAND` (the program starts when a scene is built). A malformed spec or
// a taken name is an InputError naming `--tracer-cmd`.
const TracerPlugin& register_command_tracer(const std::string& spec, double timeout_seconds);
// The registered tracers, in loading order; nullptr when `name` is not one of them.
const std::vector<const TracerPlugin*>& tracer_plugins();
const TracerPlugin* find_tracer_plugin(const std::string& name);

// Builds the tracer's scene over `mesh` (which must outlive the result). A NULL from its
// `build` is an InputError naming the file, `build` and the tracer's message.
std::unique_ptr<SceneTracer> make_abi_tracer(const TracerPlugin& plugin, const IndexedMesh& mesh);
// A program's tracer: starts it and sends the mesh (src/scene/command_tracer.cpp).
std::unique_ptr<SceneTracer> make_command_tracer(const TracerPlugin& plugin, const IndexedMesh& mesh);
// Whichever of the two `plugin` is.
std::unique_ptr<SceneTracer> make_user_tracer(const TracerPlugin& plugin, const IndexedMesh& mesh);

}  // namespace wtcheck
