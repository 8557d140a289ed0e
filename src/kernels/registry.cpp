#include "kernels/registry.h"

#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "kernels/builtin_kernels.h"
#include "kernels/plugin_kernel.h"
#include "kernels/variant_abi.h"

#ifndef WTCHECK_FMA_FLAGS
#define WTCHECK_FMA_FLAGS "-O3 -march=native -ffp-contract=fast"
#endif
#ifndef WTCHECK_FASTMATH_FLAGS
#define WTCHECK_FASTMATH_FLAGS "-Ofast -march=native"
#endif

namespace wtcheck {
namespace {

constexpr std::string_view kWoop2013 =
    "Woop, Benthin, Wald. Watertight Ray/Triangle Intersection. JCGT 2(1), 2013";
constexpr std::string_view kMoller1997 =
    "Moller, Trumbore. Fast, Minimum Storage Ray-Triangle Intersection. JGT 2(1), 1997";
constexpr std::string_view kKinChoi1995 =
    "Kin, Choi. Efficient Ray-Triangle Intersection Using Plucker Coordinates. 1995; "
    "Jones. Intersecting a Ray and a Triangle with Plucker Coordinates. Ray Tracing News 13(1), 2000";

// Each built-in kernel's description and citation, by name.
struct Text {
  std::string_view kernel, description, citation;
};
constexpr Text kText[] = {
    {"watertight", "two-sided watertight test with double fallback on zero edges (Appendix A)", kWoop2013},
    {"watertight_cull", "watertight test with backface culling and double fallback", kWoop2013},
    {"watertight_nofallback", "two-sided watertight test without the double fallback (Sec. 3.2)", kWoop2013},
    {"watertight_widefallback",
     "two-sided watertight test whose double fallback keeps double through det, depth test and t "
     "(Appendix A casts back to float)",
     kWoop2013},
    {"watertight_single",
     "two-sided watertight test with the double fallback kept in double, whose exact-zero edge values take "
     "their sign at the ray displaced by (eps, eps^2): one hit on shared edges and vertices",
     kWoop2013},
    {"watertight_single_cull", "watertight_single with backface culling", kWoop2013},
    {"moller_trumbore", "Moller-Trumbore as published: float, |det| < 1e-6 rejected, u+v <= 1", kMoller1997},
    {"moller_trumbore_double", "Moller-Trumbore as published, in double precision", kMoller1997},
    {"plucker", "Plucker-coordinate world-space edge tests in float (Kin and Choi)", kKinChoi1995},
};

#define WTCHECK_IMPL(name, Algo, culls, probe, bound) const KernelAdapter<Algo> name##_impl;
WTCHECK_FOR_EACH_BUILTIN_KERNEL(WTCHECK_IMPL)
#undef WTCHECK_IMPL

#define WTCHECK_INFO(name, Algo, culls, probe, bound) {#name, {}, {}, culls, &name##_impl, probe, {}, {}, bound},
KernelInfo kBuiltins[] = {WTCHECK_FOR_EACH_BUILTIN_KERNEL(WTCHECK_INFO)};
#undef WTCHECK_INFO
#define WTCHECK_NAME(name, Algo, culls, probe, bound) std::string_view(#name),
constexpr std::string_view kBuiltinNames[] = {WTCHECK_FOR_EACH_BUILTIN_KERNEL(WTCHECK_NAME)};
#undef WTCHECK_NAME
constexpr bool texts_follow_the_kernels() {
  if (std::size(kText) != std::size(kBuiltinNames)) return false;
  for (std::size_t i = 0; i < std::size(kText); ++i)
    if (kText[i].kernel != kBuiltinNames[i]) return false;
  return true;
}
static_assert(texts_follow_the_kernels(), "kText lists every built-in kernel, in WTCHECK_FOR_EACH_BUILTIN_KERNEL's order");

const FlagVariant kVariants[] = {{"fma", WTCHECK_FMA_FLAGS}, {"fastmath", WTCHECK_FASTMATH_FLAGS}};

// A built-in kernel compiled under other flags, reached through variant_abi.h.
class VariantKernel final : public Kernel {
 public:
  explicit VariantKernel(const wtcheck_variant_kernel_ops& ops) : ops_(ops) {}
  void intersect(const Ray& ray, std::span<const Triangle> tris, std::span<std::optional<KernelHit>> out,
                 KernelStats& stats) const override {
    PreparedRay p;
    prepare(ray, p);
    for (std::size_t i = 0; i < tris.size(); ++i) out[i] = test(p, tris[i], stats);
  }
  void prepare(const Ray& ray, PreparedRay& p) const override { ops_.prepare(&ray, p.bytes); }
  std::optional<KernelHit> test(const PreparedRay& p, const Triangle& tri, KernelStats& stats) const override {
    KernelHit h;
    if (!ops_.test(p.bytes, &tri, &h, &stats.fallbacks)) return std::nullopt;
    return h;
  }
  void set_tfar(PreparedRay& p, float tfar) const override { ops_.set_tfar(p.bytes, tfar); }

 private:
  const wtcheck_variant_kernel_ops& ops_;
};

void variant_edges(const void* ctx, const Ray& ray, const Triangle& tri, EdgeSample& s) {
  static_cast<const wtcheck_variant_kernel_ops*>(ctx)->edges(&ray, &tri, &s);
}

// A registered kernel that owns its strings and implementation.
struct Entry {
  std::string name, description, citation, flags, source;
  std::unique_ptr<Kernel> impl;
  KernelInfo info;
  wtcheck_intersect_fn plugin_fn = nullptr;
};

struct Registry {
  std::deque<Entry> entries;  // stable addresses
  std::vector<const KernelInfo*> order;
  std::vector<const KernelInfo*> plugins;

  Registry() {
    for (std::size_t i = 0; i < std::size(kBuiltins); ++i) {
      kBuiltins[i].description = kText[i].description;
      kBuiltins[i].citation = kText[i].citation;
      order.push_back(&kBuiltins[i]);
    }
    add_variant(kVariants[0], *wtcheck_variant_fma_kernels());
    add_variant(kVariants[1], *wtcheck_variant_fastmath_kernels());
  }

  void add_variant(const FlagVariant& v, const wtcheck_variant_table& table) {
    const wtcheck_variant_layout& l = table.layout;
    if (l.ray != sizeof(Ray) || l.triangle != sizeof(Triangle) || l.hit != sizeof(KernelHit) ||
        l.edge_sample != sizeof(EdgeSample) || l.prepared_max != sizeof(PreparedRay::bytes))
      throw std::logic_error("wtcheck: the @" + std::string(v.tag) + " kernels were built with another data layout");
    for (std::size_t i = 0; i < table.count; ++i) {
      const wtcheck_variant_kernel_ops& ops = table.kernels[i];
      const KernelInfo* base = find(ops.name);
      if (!base) throw std::logic_error(std::string("wtcheck: variant of unknown kernel ") + ops.name);
      Entry& e = entries.emplace_back();
      e.name = std::string(base->name) + "@" + std::string(v.tag);
      e.description = std::string(base->description) + "; built with " + std::string(v.flags);
      e.citation = std::string(base->citation);
      e.flags = std::string(v.flags);
      e.impl = std::make_unique<VariantKernel>(ops);
      e.info = {e.name, e.description, e.citation, base->culls_backfaces, e.impl.get(),
                ops.edges ? EdgeProbe(&variant_edges, &ops) : EdgeProbe(), e.flags, {}};
      order.push_back(&e.info);
    }
  }

  const KernelInfo* find(std::string_view name) const {
    for (const KernelInfo* k : order)
      if (k->name == name) return k;
    return nullptr;
  }
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

std::span<const FlagVariant> flag_variants() { return kVariants; }

std::span<const KernelInfo> all_kernels() {
  registry();  // descriptions are filled in on first use
  return kBuiltins;
}

std::vector<const KernelInfo*> registered_kernels() { return registry().order; }

std::vector<const KernelInfo*> default_kernels() {
  std::vector<const KernelInfo*> out;
  for (const KernelInfo& k : all_kernels()) out.push_back(&k);
  for (const KernelInfo* k : registry().plugins) out.push_back(k);
  return out;
}

std::vector<const KernelInfo*> variant_kernels(std::string_view tag) {
  std::vector<const KernelInfo*> out;
  for (const KernelInfo& k : all_kernels())
    if (const KernelInfo* v = find_kernel(std::string(k.name) + "@" + std::string(tag))) out.push_back(v);
  return out;
}

const KernelInfo* find_kernel(std::string_view name) { return registry().find(name); }

std::string kernel_names() {
  std::string s;
  for (const KernelInfo* k : registry().order) {
    if (!s.empty()) s += ", ";
    s += k->name;
  }
  return s;
}

const KernelInfo& register_plugin_kernel(const wtcheck_kernel& k, std::string_view source) {
  if (k.abi_version != WTCHECK_PLUGIN_ABI_VERSION)
    throw std::invalid_argument("abi_version is " + std::to_string(k.abi_version) + ", this wtcheck supports " +
                                std::to_string(WTCHECK_PLUGIN_ABI_VERSION));
  if (!k.name || !*k.name) throw std::invalid_argument("name is empty");
  if (!k.intersect) throw std::invalid_argument("intersect is null");
  std::string name = std::string("plugin:") + k.name;
  Registry& r = registry();
  if (const KernelInfo* prior = r.find(name))
    throw std::invalid_argument("kernel '" + name + "' is already registered (from " +
                                (prior->source.empty() ? std::string("the harness") : std::string(prior->source)) + ")");
  Entry& e = r.entries.emplace_back();
  e.name = std::move(name);
  e.description = "user kernel through the plugin ABI v1";
  e.source = std::string(source);
  e.flags = "(the plugin's own)";
  e.impl = std::make_unique<PluginKernel>(k.intersect);
  e.plugin_fn = k.intersect;
  e.info = {e.name, e.description, e.citation, false, e.impl.get(), EdgeProbe(), e.flags, e.source};
  r.order.push_back(&e.info);
  r.plugins.push_back(&e.info);
  return e.info;
}

const KernelInfo& register_external_kernel(std::string name, std::string description, std::string source,
                                           std::unique_ptr<Kernel> impl) {
  Registry& r = registry();
  if (r.find(name)) throw std::invalid_argument("kernel '" + name + "' is already registered");
  Entry& e = r.entries.emplace_back();
  e.name = std::move(name);
  e.description = std::move(description);
  e.source = std::move(source);
  e.flags = "(the program's own)";
  e.impl = std::move(impl);
  e.info = {e.name, e.description, e.citation, false, e.impl.get(), EdgeProbe(), e.flags, e.source};
  r.order.push_back(&e.info);
  r.plugins.push_back(&e.info);
  return e.info;
}

const KernelInfo& find_or_register_plugin_kernel(const wtcheck_kernel& k, std::string_view source) {
  if (k.name && k.intersect)
    for (const Entry& e : registry().entries)
      if (e.plugin_fn == k.intersect && e.name == std::string("plugin:") + k.name) return e.info;
  return register_plugin_kernel(k, source);
}

}  // namespace wtcheck
