#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace artis {

/// Prints progress of long work to stderr: items done, rate, time left.
/// On a terminal the line is rewritten in place; otherwise (logs, CI) a line
/// is printed at most every `min_interval_s` seconds. Silent when disabled.
class Progress {
 public:
  /// `total` may be 0 when unknown (no ETA then).
  Progress(std::string label,
           int64_t total,
           bool enabled = true,
           double min_interval_s = 2.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Sets the number of items done and prints if due.
  void Update(int64_t done);
  /// Prints the final line (also called by the destructor).
  void Finish();

  int64_t done() const { return done_; }
  /// Items per second since construction.
  double Rate() const;

 private:
  void Print(bool final_line);

  std::string label_;
  int64_t total_ = 0;
  int64_t done_ = 0;
  bool enabled_ = true;
  bool tty_ = false;
  bool finished_ = false;
  double min_interval_s_ = 2.0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace artis
