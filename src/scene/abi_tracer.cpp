#include "scene/abi_tracer.h"

#include <dlfcn.h>

#include <deque>
#include <filesystem>
#include <mutex>

#include "io/input_error.h"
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

std::string last_dl_error() {
  const char* e = dlerror();
  return e ? e : "unknown dynamic loader error";
}

bool valid_name(const char* name) {
  if (!name || !*name) return false;
  std::size_t n = 0;
  for (const char* c = name; *c; ++c, ++n) {
    const bool ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_' ||
                    *c == '-' || *c == '.';
    if (!ok || n >= 64) return false;
  }
  return true;
}

wtcheck_ray to_abi(const Ray& r) {
  wtcheck_ray a;
  for (int k = 0; k < 3; ++k) a.org[k] = r.org[k], a.dir[k] = r.dir[k];
  a.tnear = r.tnear;
  a.tfar = r.tfar;
  return a;
}

class AbiTracer final : public SceneTracer {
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
  std::string traversal() const override { return kNativeTraversal; }
  bool counts_tests() const override { return false; }
  bool culls_backfaces() const override { return (p_.table->flags & WTCHECK_TRACER_CULLS_BACKFACES) != 0; }
  std::string library() const override { return p_.library; }
  std::optional<TraceResult> trace(const Ray& ray, TraversalStats& ts, KernelStats& ks) const override {
    std::optional<TraceResult> out;
    trace_many(std::span(&ray, 1), std::span(&out, 1), ts, ks);
    return out;
  }
  // One call per batch; what comes back is checked by the effects (an index out of range,
  // a NaN t or a t outside the ray's range is an invalid hit, never trusted).
  void trace_many(std::span<const Ray> rays, std::span<std::optional<TraceResult>> out, TraversalStats&,
                  KernelStats&) const override {
    thread_local std::vector<wtcheck_ray> in;
    thread_local std::vector<wtcheck_trace_hit> hits;
    in.resize(rays.size());
    hits.assign(rays.size(), wtcheck_trace_hit{WTCHECK_TRACE_MISS, 0.0f, 0.0f, 0.0f});
    for (std::size_t i = 0; i < rays.size(); ++i) in[i] = to_abi(rays[i]);
    p_.table->closest(scene_, in.data(), in.size(), hits.data());
    for (std::size_t i = 0; i < rays.size(); ++i) {
      if (hits[i].triangle == WTCHECK_TRACE_MISS)
        out[i].reset();
      else
        out[i] = TraceResult{hits[i].t, hits[i].triangle};
    }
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
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a folder, not a tracer (a shared object)");
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "", "no such tracer file");
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "", "is not a regular file (a tracer is a shared object)");
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError(path, "", "cannot load the tracer: " + last_dl_error());
  dlerror();
  void* sym = dlsym(handle, "wtcheck_tracer_v1");
  auto refuse = [&](const std::string& field, const std::string& why) {
    dlclose(handle);
    throw InputError(path, field, why);
  };
  if (!sym) refuse("wtcheck_tracer_v1", "symbol not exported (" + last_dl_error() + ")");
  using Entry = const wtcheck_tracer* (*)(void);
  const wtcheck_tracer* t = reinterpret_cast<Entry>(sym)();
  if (!t) refuse("wtcheck_tracer_v1", "returned a null tracer");
  if (t->abi_version != WTCHECK_TRACER_ABI_VERSION)
    refuse("abi_version", "is " + std::to_string(t->abi_version) + ", this wtcheck reads version " +
                              std::to_string(WTCHECK_TRACER_ABI_VERSION));
  if (!valid_name(t->name)) refuse("name", "must be 1 to 64 letters, digits, '_', '-' or '.'");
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
  if (eq == std::string::npos || !valid_name(name.c_str()) || eq + 1 == spec.size())
    throw InputError("--tracer-cmd", "", "expected NAME=COMMAND with NAME of 1 to 64 letters, digits, '_', '-' or '.', got " +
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
