// A one-line progress bar on stderr for long commands (the libraries only report progress through
// a callback; drawing it is the app's job, DESIGN.md §2). Redrawn in place with '\r' when stderr is
// a terminal; otherwise a line at every tenth, so logs stay readable.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace hoverlab::app {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label)
      : label_(std::move(label)), start_(std::chrono::steady_clock::now()), tty_(::isatty(STDERR_FILENO) != 0) {}

  void Update(int done, int total) {
    if (total <= 0) return;
    const int percent = static_cast<int>(100.0 * done / total);
    if (!tty_ && percent / 10 == last_percent_ / 10 && done != total) return;
    if (percent == last_percent_ && done != total) return;
    last_percent_ = percent;
    constexpr int kWidth = 30;
    const int filled = kWidth * done / total;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "%s%s [%s%s] %3d%% %d/%d %.1f s%s", tty_ ? "\r" : "", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, ' ').c_str(), percent, done, total,
                 elapsed, tty_ ? "" : "\n");
    if (tty_ && done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

  double elapsed_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::string label_;
  std::chrono::steady_clock::time_point start_;
  bool tty_;
  int last_percent_ = -1;
};

}  // namespace hoverlab::app
