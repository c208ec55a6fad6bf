// limbmpc run: a sweep from YAML; limbmpc report: tables from run folders.
#include <charconv>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "experiment/config/config.hpp"
#include "experiment/sweep/report.hpp"
#include "experiment/sweep/run_folder.hpp"
#include "experiment/sweep/runner.hpp"

namespace limbmpc::cli {
namespace {

// One whole decimal number: std::stoi would take "1x" as 1.
int parse_shard_number(const std::string& text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) throw std::invalid_argument(text);
  return value;
}

void parse_shard(const std::string& text, experiment::RunOptions& o) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    o.shard_index = parse_shard_number(text.substr(0, slash));
    o.shard_count = parse_shard_number(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard takes K/N, two whole numbers, e.g. 0/4 (got '" + text + "')");
  }
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw std::invalid_argument("--shard K/N needs 0 <= K < N (got '" + text + "')");
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto opt = std::make_shared<experiment::RunOptions>();
  auto shard = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("run", "Run a sweep of trials from a YAML config (parallel, resumable, shardable)");
  sub->add_option("config", opt->config, "Sweep config (YAML)")->required()->check(CLI::ExistingFile);
  auto with = std::make_shared<std::vector<std::string>>();
  sub->add_option("--with", *with, "Lay a config file over CONFIG (before --set), e.g. --with configs/beyond_paper.yaml")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", opt->overrides, "Override a config key (key=value, YAML value)");
  sub->add_option("--jobs", opt->jobs, "Parallel trials (default: every core)")->check(CLI::Range(1, 4096));
  sub->add_option("--shard", *shard, "Run only trials with index % N == K (K/N, 0-based)");
  sub->add_flag("--resume", opt->resume, "Keep finished trials whose config is unchanged; run the rest");
  sub->add_flag("--allow-changed", opt->allow_changed, "With --resume: accept a changed config (changed trials rerun)");
  sub->add_flag("--dry-run", opt->dry_run, "List the expanded trials and exit");
  sub->add_flag("--fail-fast", opt->fail_fast, "Stop starting trials after the first failure or crash");
  sub->add_option("--out", opt->out, "Run folder (default: runs/<config name>)");
  sub->footer("Exit status: 0 every trial ran (failed trials are results), 1 a trial crashed or --fail-fast stopped, 2 bad input.");
  return {sub, [opt, shard, with] {
            if (!shard->empty()) parse_shard(*shard, *opt);
            opt->overrides = experiment::layered_overrides(opt->config, *with, opt->overrides);
            if (opt->out.empty()) opt->out = "runs/" + std::filesystem::path(opt->config).stem().string();
            return experiment::run_sweep(*opt);
          }};
}

Command add_report_command(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("report", "Rebuild summary.csv and the tables from run (or shard) folders");
  sub->add_option("dirs", *dirs, "Run folders (each with trials/)")->required()->check(CLI::ExistingDirectory);
  sub->add_option("--out", *out, "Where to write (default: the first folder)");
  sub->footer("Exit status: 0 written, 1 written but a trial crashed, 2 bad input (not run folders of one sweep).");
  return {sub, [dirs, out] {
            std::vector<std::filesystem::path> paths(dirs->begin(), dirs->end());
            const std::filesystem::path target = out->empty() ? paths.front() : std::filesystem::path(*out);
            std::filesystem::create_directories(target);
            const FileLock lock = experiment::lock_report_of(target);
            experiment::ReportResult r;
            try {
              r = experiment::write_report(paths, target);
            } catch (const std::runtime_error& e) {  // not run folders of one sweep
              std::cerr << "limbmpc report: " << e.what() << "\n";
              return kExitBadInput;
            }
            std::cerr << "limbmpc report: " << r.trials << " of " << r.trials_in_sweep << " trials, " << r.successes
                      << " succeeded, " << r.crashed << " crashed";
            if (!r.missing.empty()) std::cerr << ", " << r.missing.size() << " not finished";
            std::cerr << "\n";
            return r.crashed > 0 ? kExitFailure : kExitOk;
          }};
}

}  // namespace limbmpc::cli
