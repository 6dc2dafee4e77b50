#include "ira/core/progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "ira/core/log.h"

namespace ira {
namespace {

double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string clockText(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buffer, sizeof buffer, "%02ld:%02ld", s / 60, s % 60);
  return buffer;
}

}  // namespace

Progress::Progress(std::string label, std::size_t total, std::string unit)
    : Progress(std::move(label), total, std::move(unit), Options{}) {}

Progress::Progress(std::string label, std::size_t total, std::string unit, Options options)
    : label_(std::move(label)), total_(total), unit_(std::move(unit)), options_(options) {
  if (options_.out == nullptr) options_.out = &std::cerr;
  terminal_ = options_.terminal >= 0 ? options_.terminal == 1 : ::isatty(STDERR_FILENO) == 1;
  silent_ = options_.quiet || verbosity() == Verbosity::kQuiet;
  startSeconds_ = nowSeconds();
}

Progress::~Progress() { finish(); }

std::string Progress::statusLine(std::size_t done, double seconds) const {
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
  char rateText[64];
  std::snprintf(rateText, sizeof rateText, "%.1f %s/s", rate, unit_.c_str());
  std::string line = label_ + " ";
  if (total_ > 0) {
    const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
    if (terminal_) {
      constexpr int kWidth = 24;
      const int filled = static_cast<int>(fraction * kWidth);
      line += "[" + std::string(filled, '#') + std::string(kWidth - filled, ' ') + "] ";
    }
    char head[64];
    std::snprintf(head, sizeof head, "%3.0f%% %zu/%zu", fraction * 100.0, done, total_);
    line += head;
    line += "  ";
    line += rateText;
    const double remaining = rate > 0 ? static_cast<double>(total_ - std::min(done, total_)) / rate : NAN;
    line += "  ETA " + clockText(remaining);
  } else {
    line += std::to_string(done) + " " + unit_ + "  " + rateText;
  }
  line += "  elapsed " + clockText(seconds);
  return line;
}

void Progress::advance(std::size_t n) {
  done_.fetch_add(n, std::memory_order_relaxed);
  if (silent_) return;
  draw(false);
}

void Progress::finish() {
  if (finished_.exchange(true)) return;
  if (silent_) return;
  draw(true);
}

void Progress::draw(bool final) {
  const double now = nowSeconds();
  std::unique_lock lock(drawMutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    if (!final) return;
    lock.lock();
  }
  const double interval = terminal_ ? 0.1 : options_.lineInterval;
  if (!final && lastDrawSeconds_ >= 0 && now - lastDrawSeconds_ < interval) return;
  if (!final && lastDrawSeconds_ < 0 && !terminal_) {
    lastDrawSeconds_ = now;  // first plain line only after one interval
    return;
  }
  lastDrawSeconds_ = now;
  const std::string line = statusLine(done_.load(), now - startSeconds_);
  std::ostream& out = *options_.out;
  if (terminal_) out << "\r\033[K" << line << (final ? "\n" : "") << std::flush;
  else out << line << "\n" << std::flush;
}

}  // namespace ira
