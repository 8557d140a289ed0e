// The subcommands; each registers itself on the app and returns the action to run.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace wtcheck::cli {

using Action = std::function<int()>;

void add_list_commands(CLI::App& app, Action& action);
void add_campaign_command(CLI::App& app, Action& action);
void add_replay_command(CLI::App& app, Action& action);
void add_shrink_command(CLI::App& app, Action& action);
void add_scene_command(CLI::App& app, Action& action);
void add_verify_command(CLI::App& app, Action& action);
void add_paper_table_command(CLI::App& app, Action& action);
void add_merge_command(CLI::App& app, Action& action);
void add_report_command(CLI::App& app, Action& action);
void add_bench_command(CLI::App& app, Action& action);
void add_peers_command(CLI::App& app, Action& action);

}  // namespace wtcheck::cli
