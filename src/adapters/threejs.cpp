#include "adapters/threejs.h"

#include "io/input_error.h"
#include "scene/abi_tracer.h"

namespace wtcheck {

std::optional<std::string> threejs_command() {
#ifdef WTCHECK_THREEJS_COMMAND
  return std::string(WTCHECK_THREEJS_COMMAND);
#else
  return std::nullopt;
#endif
}

std::unique_ptr<SceneTracer> make_threejs_tracer(const IndexedMesh& mesh) {
  static const TracerPlugin peer = [] {
    TracerPlugin p;
    p.name = "threejs";
    p.path = "the threejs adapter (peers/threejs/peer.mjs)";
    p.command = threejs_command().value_or("false");
    return p;
  }();
  return make_command_tracer(peer, mesh);
}

}  // namespace wtcheck
