// limbmpc schema: the settings described once in code, as the Markdown key
// tables configs/README.md holds (test Schema.TheReadmesTableIsTheGeneratedOne
// fails when a committed table is stale): the config's keys
// (experiment/config_schema.cpp) and every controller's own options
// (controller.<name>.<option>, from their declarations).
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "common/schema.hpp"
#include "experiment/config_schema.hpp"
#include "mpc/limb_controller.hpp"

namespace limbmpc::cli {
namespace {

struct SchemaOptions {
  bool keys = false;
  bool controllers = false;
};

int run_schema(const SchemaOptions& opt) {
  const bool both = opt.keys == opt.controllers;
  if (opt.keys || both) std::cout << experiment::config_key_table();
  if (both) std::cout << "\n";
  if (opt.controllers || both) {
    std::cout << "| key | default | accepts | meaning |\n|---|---|---|---|\n";
    for (const std::string& name : mpc::controller_names())
      std::cout << schema::markdown_rows(mpc::controller_options(name), "controller." + name + ".");
  }
  return kExitOk;
}

}  // namespace

Command add_schema_command(CLI::App& app) {
  auto opt = std::make_shared<SchemaOptions>();
  CLI::App* sub = app.add_subcommand("schema", "Print the key table of the settings described in code (Markdown)");
  sub->add_flag("--keys", opt->keys, "The config's keys (without a flag: both tables)");
  sub->add_flag("--controllers", opt->controllers, "Every controller's own options, controller.<name>.<option>");
  sub->footer("Exit status: 0. configs/README.md holds both tables (\"Keys\" and \"Controller options\").");
  return {sub, [opt] { return run_schema(*opt); }};
}

}  // namespace limbmpc::cli
