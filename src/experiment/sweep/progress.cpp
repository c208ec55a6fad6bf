#include "experiment/sweep/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace limbmpc::experiment {
namespace {

std::string clock_text(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02d:%02d:%02d", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(int total)
    : total_(total), terminal_(isatty(STDERR_FILENO)), begin_(std::chrono::steady_clock::now()) {}

void Progress::kept(const std::string& id) {
  ++done_;
  print(id, "kept (done before, same config)");
}

void Progress::elsewhere(const std::string& id) {
  ++done_;
  ++elsewhere_;
  print(id, "left to another process (it holds this trial)");
}

void Progress::ran(const std::string& id, bool crashed, bool success, const std::string& what) {
  ++done_;
  ++ran_;
  if (crashed) ++crashed_;
  else if (!success) ++failed_;
  print(id, what);
}

void Progress::print(const std::string& id, const std::string& what) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
  const int finished = done_.load(), ran = ran_.load();
  // The ETA counts trials run here: kept ones took no time.
  const double eta = ran > 0 ? elapsed / ran * (total_ - finished) : 0.0;
  if (terminal_)
    std::cerr << "\r\033[K[" << finished << "/" << total_ << "] " << failed_ << " failed, " << crashed_ << " crashed, "
              << clock_text(elapsed) << " elapsed, ETA " << clock_text(eta) << "  " << id << ": " << what << std::flush;
  else
    std::cerr << "[" << finished << "/" << total_ << "] " << id << ": " << what << " (" << failed_ << " failed, "
              << crashed_ << " crashed, " << clock_text(elapsed) << " elapsed, ETA " << clock_text(eta) << ")\n";
}

void Progress::finish() const {
  if (terminal_) std::cerr << "\n";
}

}  // namespace limbmpc::experiment
