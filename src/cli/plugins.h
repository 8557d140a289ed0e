// `--plugin PATH.so`: users' kernels loaded through the ABI of include/wtcheck/plugin.h.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace wtcheck::cli {

// Adds a repeatable `--plugin` option to the subcommands that run kernels.
void add_plugin_options(CLI::App& app, std::vector<std::string>& paths);

// Loads each shared object and registers its kernel as plugin:NAME. A file that does not
// load, a missing `wtcheck_kernel_v1`, a wrong ABI version or a taken name is an
// InputError naming the file (exit 2).
void load_plugins(const std::vector<std::string>& paths);

// `--tracer PATH.so` on `scene`: users' ray casters through include/wtcheck/tracer.h,
// registered as tracer:NAME (src/scene/abi_tracer.h; its errors are InputErrors too).
void add_tracer_options(CLI::App& app, std::vector<std::string>& paths);
void load_tracers(const std::vector<std::string>& paths);

}  // namespace wtcheck::cli
