// The named kernels the harness can run, each with a description and citation: the
// built-in kernels of the pinned build, the same kernels built under other compiler flags
// (NAME@fma, NAME@fastmath) and users' kernels loaded as plugins (plugin:NAME).
#pragma once

#include <memory>

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "kernels/edge_probe.h"
#include "kernels/hit_point.h"
#include "kernels/kernel.h"
#include "wtcheck/plugin.h"

namespace wtcheck {

struct KernelInfo {
  std::string_view name;
  std::string_view description;
  std::string_view citation;
  bool culls_backfaces = false;  // only front faces (U, V, W >= 0 side) are expected hits
  const Kernel* impl = nullptr;
  // Watertight-family float kernels: the same 2D stage, instrumented (else empty).
  EdgeProbe edges = nullptr;
  // The compiler flags the kernel was built with ("" for the pinned build's flags;
  // a plugin's are its own and unknown to the harness).
  std::string_view flags = {};
  std::string_view source = {};  // a plugin's shared object, else ""
  // The kernel's claimed error bound for the hit point o + t d (kernels/hit_point.h);
  // null when it claims none (then the spawn policy normal_bound does not apply).
  HitPointBound hit_point_bound = nullptr;
};

// The flag sets the built-in kernels are built again with; a variant's name is NAME@TAG.
struct FlagVariant {
  std::string_view tag;    // "fma", "fastmath"
  std::string_view flags;  // as passed to the compiler
};
std::span<const FlagVariant> flag_variants();

// The built-in kernels of the pinned build.
std::span<const KernelInfo> all_kernels();
// Every registered kernel: built-ins, flag variants, then plugins in loading order.
std::vector<const KernelInfo*> registered_kernels();
// What `--kernels all` means: the built-ins and the loaded plugins (not the variants).
std::vector<const KernelInfo*> default_kernels();
// The built-ins as built with flag set `tag` (`--kernels all@TAG`); empty if unknown.
std::vector<const KernelInfo*> variant_kernels(std::string_view tag);
const KernelInfo* find_kernel(std::string_view name);
std::string kernel_names();  // comma-separated, for error messages

// Registers a plugin's kernel as "plugin:NAME". Throws std::invalid_argument when the
// ABI version is not 1, a field is missing or the name is taken. Not thread-safe: plugins
// are registered before any campaign starts.
const KernelInfo& register_plugin_kernel(const wtcheck_kernel& k, std::string_view source);
// The same, except that a kernel registered before with the same name and intersect
// function is returned instead of being refused (run_gate registers on every call).
const KernelInfo& find_or_register_plugin_kernel(const wtcheck_kernel& k, std::string_view source);
// Registers a kernel the harness does not own the code of (cmd:NAME, a program): it is
// listed with the plugins (`--kernels all` includes it) and is two-sided.
const KernelInfo& register_external_kernel(std::string name, std::string description, std::string source,
                                           std::unique_ptr<Kernel> impl);

}  // namespace wtcheck
