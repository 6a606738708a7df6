// Progress: a one-line progress bar on stderr for long work (only when stderr is a terminal).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>

namespace airbrush::cli {

class Progress {
 public:
  Progress(std::string label, int total) : label_(std::move(label)), total_(total), tty_(isatty(2)) {
    draw();
  }
  ~Progress() {
    if (tty_) std::fprintf(stderr, "\n");
  }
  void step() {
    ++done_;
    draw();
  }

 private:
  void draw() const {
    if (!tty_) return;
    const int width = 30, filled = total_ > 0 ? width * done_ / total_ : width;
    std::fprintf(stderr, "\r%s [%s%s] %d/%d", label_.c_str(), std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), done_, total_);
    std::fflush(stderr);
  }
  std::string label_;
  int total_ = 0, done_ = 0;
  bool tty_ = false;
};

}  // namespace airbrush::cli
