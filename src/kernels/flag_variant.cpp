// The built-in kernels compiled again under another flag set (see src/CMakeLists.txt):
// `-O3 -march=native -ffp-contract=fast` gives the NAME@fma kernels and
// `-Ofast -march=native` the NAME@fastmath kernels. The same headers as the pinned build
// are included, but the macro below renames their namespace, so that every type, inline
// function and template instantiation of this translation unit is its own and cannot be
// merged by the linker with the pinned one. Only src/kernels/variant_abi.h crosses over.
#include <cstring>
#include <new>
#include <optional>
#include <type_traits>
#include <utility>

#include "kernels/variant_abi.h"

#ifndef WTCHECK_VARIANT_TAG
#error "WTCHECK_VARIANT_TAG (fma or fastmath) must be defined by the build"
#endif
#define WTCHECK_CAT2(a, b) a##b
#define WTCHECK_CAT(a, b) WTCHECK_CAT2(a, b)
#define wtcheck WTCHECK_CAT(wtcheck_variant_, WTCHECK_VARIANT_TAG)
#define WTCHECK_VARIANT_ENTRY WTCHECK_CAT(WTCHECK_CAT(wtcheck_variant_, WTCHECK_VARIANT_TAG), _kernels)

#include "kernels/builtin_kernels.h"

namespace wtcheck {
namespace {

constexpr std::size_t kPreparedMax = 192;

template <class Algo>
struct Ops {
  using Pre = decltype(Algo::prepare(std::declval<const Ray&>()));
  static_assert(sizeof(Pre) <= kPreparedMax && alignof(Pre) <= 16 && std::is_trivially_copyable_v<Pre>);

  static void prepare(const void* ray, void* prepared) {
    Ray r;
    std::memcpy(&r, ray, sizeof r);
    new (prepared) Pre(Algo::prepare(r));
  }
  static int test(const void* prepared, const void* tri, void* hit, std::uint64_t* fallbacks) {
    Triangle t;
    std::memcpy(&t, tri, sizeof t);
    KernelStats stats;
    const std::optional<KernelHit> h = Algo::intersect(*std::launder(static_cast<const Pre*>(prepared)), t, stats);
    *fallbacks += stats.fallbacks;
    if (!h) return 0;
    std::memcpy(hit, &*h, sizeof(KernelHit));
    return 1;
  }
  static void set_tfar(void* prepared, float tfar) {
    Pre* p = std::launder(static_cast<Pre*>(prepared));
    p->tfar = decltype(p->tfar)(tfar);
  }
};

template <auto Probe>
void edges(const void* ray, const void* tri, void* sample) {
  Ray r;
  Triangle t;
  std::memcpy(&r, ray, sizeof r);
  std::memcpy(&t, tri, sizeof t);
  EdgeSample s;
  Probe(r, {&t, 1}, {&s, 1});
  std::memcpy(sample, &s, sizeof s);
}

template <auto Probe>
constexpr auto edges_of() {
  if constexpr (std::is_same_v<decltype(Probe), std::nullptr_t>)
    return static_cast<void (*)(const void*, const void*, void*)>(nullptr);
  else
    return &edges<Probe>;
}

#define WTCHECK_VARIANT_OPS(name, Algo, culls, probe, bound) \
  {#name, &Ops<Algo>::prepare, &Ops<Algo>::test, &Ops<Algo>::set_tfar, edges_of<probe>()},
const wtcheck_variant_kernel_ops kOps[] = {WTCHECK_FOR_EACH_BUILTIN_KERNEL(WTCHECK_VARIANT_OPS)};
#undef WTCHECK_VARIANT_OPS

const wtcheck_variant_table kTable = {
    {sizeof(Ray), sizeof(Triangle), sizeof(KernelHit), sizeof(EdgeSample), kPreparedMax},
    kOps,
    sizeof(kOps) / sizeof(kOps[0])};

}  // namespace
}  // namespace wtcheck

extern "C" const wtcheck_variant_table* WTCHECK_VARIANT_ENTRY(void) { return &wtcheck::kTable; }
