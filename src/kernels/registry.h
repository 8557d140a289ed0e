// The named kernels the harness can run, each with a description and citation.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "kernels/edge_probe.h"
#include "kernels/kernel.h"

namespace wtcheck {

struct KernelInfo {
  std::string_view name;
  std::string_view description;
  std::string_view citation;
  bool culls_backfaces = false;  // only front faces (U, V, W >= 0 side) are expected hits
  const Kernel* impl = nullptr;
  // Watertight-family float kernels: the same 2D stage, instrumented (else nullptr).
  EdgeProbe edges = nullptr;
};

std::span<const KernelInfo> all_kernels();
const KernelInfo* find_kernel(std::string_view name);
std::string kernel_names();  // comma-separated, for error messages

}  // namespace wtcheck
