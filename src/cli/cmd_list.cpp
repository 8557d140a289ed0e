// `wtcheck kernels` and `wtcheck generators`.
#include <fmt/format.h>

#include "cli/commands.h"
#include "generators/generator.h"
#include "kernels/registry.h"

namespace wtcheck::cli {

void add_list_commands(CLI::App& app, Action& action) {
  auto* k = app.add_subcommand("kernels", "list the registered kernels");
  k->callback([&action] {
    action = [] {
      for (const KernelInfo& i : all_kernels())
        fmt::print("{:<24} {}\n{:<24} [{}]\n", i.name, i.description, "", i.citation);
      return 0;
    };
  });
  auto* g = app.add_subcommand("generators", "list the case generators");
  g->callback([&action] {
    action = [] {
      for (const GeneratorInfo& i : all_generators()) fmt::print("{:<16} {}\n", i.name, i.description);
      return 0;
    };
  });
}

}  // namespace wtcheck::cli
