#include "tools/sweep/progress_display.hpp"

#include <cmath>
#include <cstdio>

namespace bipednav::sweep {

ProgressDisplay::ProgressDisplay(std::ostream& out, int total, bool live)
    : out_(out), total_(total), live_(live), start_(std::chrono::steady_clock::now()) {}

std::string ProgressDisplay::Clock(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  }
  return buffer;
}

void ProgressDisplay::Finished(bool failed, const std::string& line) {
  ++done_;
  failed_ += failed ? 1 : 0;
  if (live_ && drawn_) out_ << "\r\033[K";
  out_ << "[" << done_ << "/" << total_ << "] " << line << "\n";
  if (live_) Draw();
  out_.flush();
}

void ProgressDisplay::Tick(int running) {
  running_ = running;
  if (live_) Draw();
}

void ProgressDisplay::Close() {
  if (live_ && drawn_) out_ << "\r\033[K";
  out_.flush();
  drawn_ = false;
}

void ProgressDisplay::Draw() {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int width = 24;
  const int filled = total_ > 0 ? width * done_ / total_ : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  out_ << "\r\033[K[" << bar << "] " << done_ << "/" << total_ << " runs";
  if (failed_ > 0) out_ << "  " << failed_ << " failed";
  out_ << "  " << running_ << " running  elapsed " << Clock(elapsed);
  if (done_ > 0 && done_ < total_) out_ << "  ETA " << Clock(elapsed / done_ * (total_ - done_));
  out_.flush();
  drawn_ = true;
}

}  // namespace bipednav::sweep
