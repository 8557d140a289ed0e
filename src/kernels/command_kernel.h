// A kernel in another language: a program speaking the process protocol in pairs mode
// (docs/tracer_protocol.md), registered as cmd:NAME with `--kernel-cmd NAME=COMMAND`. It
// gets every pair of a case in one batch.
#pragma once

#include <string>

#include "kernels/registry.h"

namespace wtcheck {

// Starts the program, exchanges the hello frames and registers cmd:NAME. A malformed
// spec, a taken name or a peer that does not answer is an InputError (exit 2).
const KernelInfo& register_command_kernel(const std::string& spec, double timeout_seconds);
// The same under a name of the harness's own (an adapter's, e.g. threejs_ray), no prefix.
const KernelInfo& register_named_command_kernel(const std::string& name, const std::string& command,
                                                double timeout_seconds);

}  // namespace wtcheck
