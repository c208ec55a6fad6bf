// Replays committed fuzz inputs through the same entry functions as the
// libFuzzer binaries, with the normal compiler and build:
//   fuzz_replay TARGET FILE_OR_DIR...
// Fails if any input breaks a promise, takes longer than kSlowSeconds, or if
// no input was found at all (a missing corpus must not pass silently).
// Paths that do not exist are skipped with a note.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_targets.hpp"

namespace fs = std::filesystem;

namespace {

// A hang in the release build, not a slow machine: inputs take milliseconds.
constexpr double kSlowSeconds = 10.0;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: fuzz_replay TARGET FILE_OR_DIR...\n";
    return 2;
  }
  const std::string target = argv[1];
  const auto* found = std::find_if(std::begin(limbmpc::fuzz::kTargets), std::end(limbmpc::fuzz::kTargets),
                                   [&](const auto& t) { return target == t.name; });
  if (found == std::end(limbmpc::fuzz::kTargets)) {
    std::cerr << "fuzz_replay: unknown target '" << target << "'\n";
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    const fs::path p = argv[i];
    if (fs::is_directory(p)) {
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      // A target may have no regression inputs yet; the corpus must exist (see below).
      std::cout << "fuzz_replay: " << p.string() << " does not exist, skipped\n";
    }
  }
  std::sort(files.begin(), files.end());
  int failures = 0;
  double slowest = 0.0;
  for (const fs::path& f : files) {
    const std::string input = read_bytes(f);
    const auto start = std::chrono::steady_clock::now();
    try {
      found->run(input);
    } catch (const std::exception& e) {  // Violation, or whatever escaped the entry function
      std::cerr << "FAIL " << f.string() << ": " << e.what() << "\n";
      ++failures;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    slowest = std::max(slowest, seconds);
    if (seconds > kSlowSeconds) {
      std::cerr << "FAIL " << f.string() << ": took " << seconds << " s\n";
      ++failures;
    }
  }
  std::cout << "fuzz_replay " << target << ": " << files.size() << " inputs, " << failures << " failed, slowest "
            << slowest << " s\n";
  if (files.empty()) {
    std::cerr << "fuzz_replay: no inputs\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
