#include "cli/plugins.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "io/input_error.h"
#include "io/shared_object.h"
#include "kernels/command_kernel.h"
#include "kernels/registry.h"
#include "scene/abi_tracer.h"
#include "wtcheck/plugin.h"

namespace wtcheck::cli {
namespace {

constexpr const char* kPluginCommands[] = {"campaign", "scene", "verify", "bench", "replay", "shrink", "kernels"};
constexpr const char* kTracerCommands[] = {"scene", "bench", "peers", "replay"};
constexpr const char* kKernelCmdCommands[] = {"campaign", "replay", "shrink", "scene"};

}  // namespace

void add_plugin_options(CLI::App& app, std::vector<std::string>& paths) {
  for (const char* name : kPluginCommands) {
    CLI::App* sub = nullptr;
    try {
      sub = app.get_subcommand(name);
    } catch (const CLI::OptionNotFound&) {
      continue;
    }
    sub->add_option("--plugin", paths, "a shared object exporting wtcheck_kernel_v1 (repeatable); its kernel is plugin:NAME")
        ->take_all();
  }
}

void add_tracer_options(CLI::App& app, PeerOptions& o) {
  for (const char* name : kTracerCommands) {
    CLI::App* sub = app.get_subcommand(name);
    sub->add_option("--tracer", o.tracers,
                    "a shared object exporting wtcheck_tracer_v1 (repeatable); its ray caster is tracer:NAME")
        ->take_all();
    sub->add_option("--tracer-cmd", o.tracer_cmds,
                    "NAME=COMMAND: a program speaking the process protocol (docs/tracer_protocol.md), as tracer:NAME")
        ->take_all();
  }
  for (const char* name : kKernelCmdCommands) {
    CLI::App* sub = app.get_subcommand(name);
    sub->add_option("--kernel-cmd", o.kernel_cmds,
                    "NAME=COMMAND: a kernel program speaking the process protocol in pairs mode, as cmd:NAME")
        ->take_all();
    sub->add_option("--peer-timeout", o.timeout, "seconds a program may take for one answer (default 30)");
  }
}

void load_tracers(const PeerOptions& o) {
  double timeout = 30;
  if (!o.timeout.empty()) {
    char* end = nullptr;
    timeout = std::strtod(o.timeout.c_str(), &end);
    if (o.timeout.empty() || *end != '\0' || !(timeout > 0 && timeout <= 86400))
      throw InputError("--peer-timeout", "", "expected seconds in (0, 86400], got " + quote_input(o.timeout));
  }
  for (const std::string& path : o.tracers) load_tracer_plugin(path);
  for (const std::string& spec : o.tracer_cmds) register_command_tracer(spec, timeout);
  for (const std::string& spec : o.kernel_cmds) register_command_kernel(spec, timeout);
}

void load_plugins(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    void* handle = nullptr;
    void* sym = open_shared_object(path, "wtcheck_kernel_v1", "plugin", handle);
    using Entry = const wtcheck_kernel* (*)(void);
    const wtcheck_kernel* k = reinterpret_cast<Entry>(sym)();
    if (!k) {
      close_shared_object(handle);
      throw InputError(path, "wtcheck_kernel_v1", "returned a null kernel");
    }
    try {
      register_plugin_kernel(*k, path);
    } catch (const std::invalid_argument& e) {
      close_shared_object(handle);
      const std::string what = e.what();
      const std::string field = what.starts_with("abi_version") ? "abi_version"
                                : what.starts_with("intersect") ? "intersect"
                                                                : "name";
      throw InputError(path, field, what);
    }
    // The handle stays open: the kernel is used until the process exits.
  }
}

}  // namespace wtcheck::cli
