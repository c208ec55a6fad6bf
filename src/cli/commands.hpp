// Each subcommand registers itself on the root CLI11 app and runs through
// a callback that returns the process exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace limbmpc::cli {

// Exit codes shared by all subcommands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // the computation ran and failed
inline constexpr int kExitBadInput = 2;    // config, file or argument errors

// A registered subcommand and what to run when it was chosen.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};

Command add_model_command(CLI::App& app);
Command add_qp_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_hold_command(CLI::App& app);
Command add_trial_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_report_command(CLI::App& app);
Command add_video_command(CLI::App& app);
Command add_filmstrip_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_scene_command(CLI::App& app);
Command add_schema_command(CLI::App& app);

}  // namespace limbmpc::cli
