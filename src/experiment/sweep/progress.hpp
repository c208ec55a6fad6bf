// A sweep's progress on stderr: one rewritten line with counts and an ETA on
// a terminal, one plain line per finished trial otherwise (logs, Slurm).
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace limbmpc::experiment {

class Progress {
 public:
  explicit Progress(int total);

  // Counts one trial as ended and prints `what` for it.
  void kept(const std::string& id);                    // done before, same config
  void elsewhere(const std::string& id);               // another process holds it
  void ran(const std::string& id, bool crashed, bool success, const std::string& what);
  void finish() const;  // ends the terminal's progress line

  int ran_count() const { return ran_; }
  int elsewhere_count() const { return elsewhere_; }

 private:
  void print(const std::string& id, const std::string& what);

  const int total_;
  std::atomic<int> done_{0}, ran_{0}, failed_{0}, crashed_{0}, elsewhere_{0};
  std::mutex mutex_;
  const bool terminal_;
  const std::chrono::steady_clock::time_point begin_;
};

}  // namespace limbmpc::experiment
