#include <exception>
#include <iostream>
#include <vector>

#include "cli/commands.hpp"
#include "common/yaml_reader.hpp"
#include "common/version.hpp"

int main(int argc, char** argv) {
  using namespace limbmpc::cli;
  CLI::App app{"limbmpc: batch experiments for robotic limb repositioning via MPC "
               "(Chow & Kemp), simulated in MuJoCo"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(limbmpc::kVersion) + " (" +
                                        limbmpc::kGitCommit + ")");

  const std::vector<Command> commands = {
      add_model_command(app),
      add_qp_command(app),
      add_render_command(app),
      add_hold_command(app),
      add_trial_command(app),
      add_run_command(app),
      add_report_command(app),
      add_video_command(app),
      add_filmstrip_command(app),
      add_view_command(app),
      add_scene_command(app),
      add_schema_command(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (const Command& command : commands)
      if (command.app->parsed()) return command.run();
  } catch (const limbmpc::yaml::ConfigError& e) {
    std::cerr << "limbmpc: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "limbmpc: invalid input: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "limbmpc: " << e.what() << '\n';
    return kExitFailure;
  }
  return kExitFailure;
}
