#include "artis/util/progress.h"

#include <unistd.h>

#include <cmath>
#include <utility>

namespace artis {
namespace {

std::string FormatSeconds(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  const int total = static_cast<int>(std::lround(s));
  if (total >= 3600) {
    std::snprintf(
        buf, sizeof(buf), "%dh%02dm", total / 3600, (total / 60) % 60);
  } else if (total >= 60) {
    std::snprintf(buf, sizeof(buf), "%dm%02ds", total / 60, total % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ds", total);
  }
  return buf;
}

}  // namespace

Progress::Progress(std::string label,
                   int64_t total,
                   bool enabled,
                   double min_interval_s)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) != 0),
      min_interval_s_(min_interval_s),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() { Finish(); }

double Progress::Rate() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  return elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
}

void Progress::Update(int64_t done) {
  done_ = done;
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since >= (tty_ ? 0.2 : min_interval_s_)) {
    last_print_ = now;
    Print(false);
  }
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (enabled_) Print(true);
}

void Progress::Print(bool final_line) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
          .count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  std::string line = label_ + ": " + std::to_string(done_);
  if (total_ > 0) {
    line += "/" + std::to_string(total_);
    char pct[16];
    std::snprintf(
        pct,
        sizeof(pct),
        " (%.0f%%)",
        100.0 * static_cast<double>(done_) / static_cast<double>(total_));
    line += pct;
  }
  char r[48];
  std::snprintf(r, sizeof(r), ", %.1f/s", rate);
  line += r;
  if (final_line) {
    line += ", took " + FormatSeconds(elapsed);
  } else if (total_ > 0 && rate > 0) {
    line += ", " + FormatSeconds(static_cast<double>(total_ - done_) / rate) +
            " left";
  }
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

}  // namespace artis
