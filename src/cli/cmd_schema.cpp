// limbmpc schema: the settings described once in code, as the Markdown key
// table configs/README.md holds (test Schema.TheReadmesTableIsTheGeneratedOne
// fails when the committed table is stale). Today: every controller's own
// options (controller.<name>.<option>), from their declarations.
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "common/schema.hpp"
#include "mpc/limb_controller.hpp"

namespace limbmpc::cli {
namespace {

struct SchemaOptions {
  bool controllers = false;
};

int run_schema(const SchemaOptions&) {
  std::cout << "| key | default | accepts | meaning |\n|---|---|---|---|\n";
  for (const std::string& name : mpc::controller_names())
    std::cout << schema::markdown_rows(mpc::controller_options(name), "controller." + name + ".");
  return kExitOk;
}

}  // namespace

Command add_schema_command(CLI::App& app) {
  auto opt = std::make_shared<SchemaOptions>();
  CLI::App* sub = app.add_subcommand("schema", "Print the key table of the settings described in code (Markdown)");
  sub->add_flag("--controllers", opt->controllers,
                "Every controller's own options, controller.<name>.<option> (the default, and today the only table)");
  sub->footer("Exit status: 0. configs/README.md, \"Controller options\", holds its output.");
  return {sub, [opt] { return run_schema(*opt); }};
}

}  // namespace limbmpc::cli
