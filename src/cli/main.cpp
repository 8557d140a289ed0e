// wtcheck: a robustness verification harness for ray/triangle intersection.
// Exit codes: 0 pass, 1 gate failed, 2 usage or input error.
#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "cli/plugins.h"
#include "io/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"wtcheck: verify ray/triangle intersection kernels against an exact oracle"};
  app.require_subcommand(1);
  wtcheck::cli::Action action;
  wtcheck::cli::add_list_commands(app, action);
  wtcheck::cli::add_campaign_command(app, action);
  wtcheck::cli::add_replay_command(app, action);
  wtcheck::cli::add_shrink_command(app, action);
  wtcheck::cli::add_scene_command(app, action);
  wtcheck::cli::add_verify_command(app, action);
  wtcheck::cli::add_paper_table_command(app, action);
  wtcheck::cli::add_report_command(app, action);
  wtcheck::cli::add_bench_command(app, action);
  wtcheck::cli::add_merge_command(app, action);
  wtcheck::cli::add_peers_command(app, action);
  std::vector<std::string> plugins;
  wtcheck::cli::add_plugin_options(app, plugins);
  wtcheck::cli::PeerOptions peers;
  wtcheck::cli::add_tracer_options(app, peers);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    wtcheck::cli::load_plugins(plugins);
    wtcheck::cli::load_tracers(peers);
    return action ? action() : 2;
  } catch (const wtcheck::InputError& e) {
    std::cerr << "wtcheck: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wtcheck: error: " << e.what() << "\n";
    return 2;
  }
}
