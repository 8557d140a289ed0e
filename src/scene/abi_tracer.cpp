#include "scene/abi_tracer.h"

#include <deque>
#include <filesystem>
#include <mutex>

#include "io/input_error.h"
#include "io/shared_object.h"
#include "kernels/plugin_kernel.h"
#include "wtcheck/tracer.h"

namespace wtcheck {
namespace {

struct Registry {
  std::mutex mutex;
  std::deque<TracerPlugin> plugins;  // stable addresses
  std::vector<const TracerPlugin*> order;
};
Registry& registry() {
  static Registry r;
  return r;
}

const TracerPlugin& add(TracerPlugin p) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.plugins.push_back(std::move(p));
  r.order.push_back(&r.plugins.back());
  return r.plugins.back();
}

class AbiTracer final : public BatchSceneTracer {
 public:
  AbiTracer(const TracerPlugin& p, const IndexedMesh& mesh) : p_(p) {
    vertices_.reserve(3 * mesh.vertices.size());
    for (const Vec3f& v : mesh.vertices)
      for (int k = 0; k < 3; ++k) vertices_.push_back(v[k]);
    indices_.reserve(3 * mesh.faces.size());
    for (const auto& f : mesh.faces)
      for (std::uint32_t i : f) indices_.push_back(i);
    mesh_ = {vertices_.data(), std::uint32_t(mesh.vertices.size()), indices_.data(), std::uint32_t(mesh.faces.size())};
    const char* error = nullptr;
    scene_ = p.table->build(&mesh_, &error);
    if (!scene_)
      throw InputError(p.path, "build", std::string("the tracer could not build the scene: ") + (error ? error : "no message"));
  }
  ~AbiTracer() override { p_.table->destroy(scene_); }
  std::string kernel() const override { return p_.name; }
  bool culls_backfaces() const override { return (p_.table->flags & WTCHECK_TRACER_CULLS_BACKFACES) != 0; }
  std::string library() const override { return p_.library; }
  // One call per batch; what comes back is checked by the effects (an index out of range,
  // a NaN t or a t outside the ray's range is an invalid hit, never trusted).
  void trace_many(std::span<const Ray> rays, std::span<std::optional<TraceResult>> out, TraversalStats&,
                  KernelStats&) const override {
    thread_local std::vector<wtcheck_ray> in;
    thread_local std::vector<wtcheck_trace_hit> hits;
    in.resize(rays.size());
    hits.assign(rays.size(), wtcheck_trace_hit{WTCHECK_TRACE_MISS, 0.0f, 0.0f, 0.0f});
    for (std::size_t i = 0; i < rays.size(); ++i) in[i] = to_plugin_ray(rays[i]);
    p_.table->closest(scene_, in.data(), in.size(), hits.data());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (hits[i].triangle == WTCHECK_TRACE_MISS)
        out[i].reset();
      else
        out[i] = TraceResult{hits[i].t, hits[i].triangle};
    }
  }
  // The table's all_hits, asked again with room for all when the first answer overflows.
  bool all_hits(const Ray& ray, std::vector<TraceResult>& out) const override {
    out.clear();
    if (!p_.table->all_hits) return false;
    thread_local std::vector<wtcheck_trace_hit> hits(64);
    const wtcheck_ray r = to_plugin_ray(ray);
    std::size_t n = p_.table->all_hits(scene_, &r, hits.data(), hits.size());
    if (n > hits.size()) {
      if (n > mesh_.triangle_count) n = mesh_.triangle_count;  // no more hits than triangles
      hits.resize(n);
      n = std::min(p_.table->all_hits(scene_, &r, hits.data(), hits.size()), hits.size());
    }
    for (std::size_t i = 0; i < n; ++i) out.push_back(TraceResult{hits[i].t, hits[i].triangle});
    return true;
  }

 private:
  const TracerPlugin& p_;
  std::vector<float> vertices_;
  std::vector<std::uint32_t> indices_;
  wtcheck_mesh mesh_{};
  void* scene_ = nullptr;
};

}  // namespace

const TracerPlugin& load_tracer_plugin(const std::string& path) {
  void* handle = nullptr;
  void* sym = open_shared_object(path, "wtcheck_tracer_v1", "tracer", handle);
  auto refuse = [&](const std::string& field, const std::string& why) {
    close_shared_object(handle);
    throw InputError(path, field, why);
  };
  using Entry = const wtcheck_tracer* (*)(void);
  const wtcheck_tracer* t = reinterpret_cast<Entry>(sym)();
  if (!t) refuse("wtcheck_tracer_v1", "returned a null tracer");
  if (t->abi_version != WTCHECK_TRACER_ABI_VERSION)
    refuse("abi_version", "is " + std::to_string(t->abi_version) + ", this wtcheck reads version " +
                              std::to_string(WTCHECK_TRACER_ABI_VERSION));
  if (!t->name || !valid_user_name(t->name)) refuse("name", std::string("must be ") + kUserNameRule);
  if (!t->build) refuse("build", "is NULL");
  if (!t->closest) refuse("closest", "is NULL");
  if (!t->destroy) refuse("destroy", "is NULL");
  if (t->flags & ~(WTCHECK_TRACER_CULLS_BACKFACES | WTCHECK_TRACER_DOUBLE))
    refuse("flags", "has bits this ABI version does not define");
  const std::string name = std::string(kTracerPrefix) + t->name;
  if (const TracerPlugin* p = find_tracer_plugin(name))
    refuse("name", quote_input(name) + " is already registered (by " + p->path + ")");
  TracerPlugin p;
  p.name = name;
  p.path = path;
  p.library = t->library ? t->library : "";
  p.table = t;
  return add(std::move(p));  // the handle stays open for the process's lifetime
}

const TracerPlugin& register_command_tracer(const std::string& spec, double timeout_seconds) {
  const auto eq = spec.find('=');
  const std::string name = eq == std::string::npos ? "" : spec.substr(0, eq);
  if (eq == std::string::npos || !valid_user_name(name) || eq + 1 == spec.size())
    throw InputError("--tracer-cmd", "", std::string("expected NAME=COMMAND with NAME of ") + kUserNameRule + ", got " +
                                             quote_input(spec));
  const std::string full = std::string(kTracerPrefix) + name;
  if (const TracerPlugin* p = find_tracer_plugin(full))
    throw InputError("--tracer-cmd", "", quote_input(full) + " is already registered (by " + p->path + ")");
  TracerPlugin p;
  p.name = full;
  p.path = "--tracer-cmd " + name;
  p.command = spec.substr(eq + 1);
  p.timeout_seconds = timeout_seconds;
  return add(std::move(p));
}

std::unique_ptr<SceneTracer> make_user_tracer(const TracerPlugin& plugin, const IndexedMesh& mesh) {
  return plugin.table ? make_abi_tracer(plugin, mesh) : make_command_tracer(plugin, mesh);
}

const std::vector<const TracerPlugin*>& tracer_plugins() { return registry().order; }

const TracerPlugin* find_tracer_plugin(const std::string& name) {
  for (const TracerPlugin* p : registry().order)
    if (p->name == name) return p;
  return nullptr;
}

std::unique_ptr<SceneTracer> make_abi_tracer(const TracerPlugin& plugin, const IndexedMesh& mesh) {
  return std::make_unique<AbiTracer>(plugin, mesh);
}

}  // namespace wtcheck
