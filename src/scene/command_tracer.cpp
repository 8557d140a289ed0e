// A tracer in another language: a program speaking the process protocol in scene mode
// (docs/tracer_protocol.md), started when the scene is built, sent the mesh once and then
// batches of rays.
#include <memory>

#include "io/input_error.h"
#include "io/peer_process.h"
#include "scene/abi_tracer.h"
#include "wtcheck/tracer.h"

namespace wtcheck {
namespace {

class CommandTracer final : public BatchSceneTracer {
 public:
  CommandTracer(const TracerPlugin& p, const IndexedMesh& mesh)
      : p_(p), peer_(p.path, p.command, PeerMode::scene, p.timeout_seconds) {
    if (peer_.flags() & ~(WTCHECK_TRACER_CULLS_BACKFACES | WTCHECK_TRACER_DOUBLE))
      throw InputError(p.path, "flags", "has bits this protocol version does not define");
    std::vector<float> v;
    v.reserve(3 * mesh.vertices.size());
    for (const Vec3f& x : mesh.vertices)
      for (int k = 0; k < 3; ++k) v.push_back(x[k]);
    std::vector<std::uint32_t> idx;
    idx.reserve(3 * mesh.faces.size());
    for (const auto& f : mesh.faces)
      for (std::uint32_t i : f) idx.push_back(i);
    peer_.send_mesh(v, idx);
    library_ = peer_.library();
  }
  std::string kernel() const override { return p_.name; }
  bool culls_backfaces() const override { return (peer_.flags() & WTCHECK_TRACER_CULLS_BACKFACES) != 0; }
  std::string library() const override { return library_; }
  void trace_many(std::span<const Ray> rays, std::span<std::optional<TraceResult>> out, TraversalStats&,
                  KernelStats&) const override {
    thread_local std::vector<PeerRay> in;
    thread_local std::vector<PeerHit> hits;
    in.resize(rays.size());
    hits.resize(rays.size());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      in[i] = {{r.org[0], r.org[1], r.org[2], r.dir[0], r.dir[1], r.dir[2], r.tnear, r.tfar}};
    }
    peer_.closest(in.data(), in.size(), hits.data());
    // Checked by the effects like any tracer's answers (invalid_hits).
    for (std::size_t i = 0; i < rays.size(); ++i)
      out[i] = hits[i].index == WTCHECK_TRACE_MISS ? std::nullopt : std::optional(TraceResult{hits[i].t, hits[i].index});
  }

 private:
  const TracerPlugin& p_;
  mutable PeerProcess peer_;
  std::string library_;
};

}  // namespace

std::unique_ptr<SceneTracer> make_command_tracer(const TracerPlugin& plugin, const IndexedMesh& mesh) {
  return std::make_unique<CommandTracer>(plugin, mesh);
}

}  // namespace wtcheck
