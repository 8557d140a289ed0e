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

// Users' ray casters and programs: `--tracer PATH.so` (include/wtcheck/tracer.h) and
// `--tracer-cmd NAME=COMMAND` on `scene`, registered as tracer:NAME; `--kernel-cmd
// NAME=COMMAND` on the commands that run kernels, registered as cmd:NAME; `--peer-timeout`
// for the programs (docs/tracer_protocol.md). Their errors are InputErrors too.
struct PeerOptions {
  std::vector<std::string> tracers, tracer_cmds, kernel_cmds;
  std::string timeout;
};
void add_tracer_options(CLI::App& app, PeerOptions& options);
void load_tracers(const PeerOptions& options);

}  // namespace wtcheck::cli
