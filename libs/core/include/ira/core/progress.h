#pragma once
// Progress of long work. On a terminal: one redrawn line with a bar, the rate and the ETA. Not on a
// terminal (logs, CI): a plain line every `lineInterval` seconds and at the end. Silent when the
// verbosity is kQuiet (log.h). advance() is thread-safe and cheap (redraws at most 10 times a
// second), so parallel bodies may call it.

#include <atomic>
#include <cstddef>
#include <iosfwd>
#include <mutex>
#include <string>

namespace ira {

class Progress {
 public:
  struct Options {
    std::ostream* out = nullptr;  // nullptr = std::cerr
    int terminal = -1;            // -1 = detect with isatty(stderr); 0 = plain lines; 1 = bar
    double lineInterval = 5.0;    // seconds between plain lines
    bool quiet = false;           // also silenced when verbosity() is kQuiet
  };

  // total = 0 when the amount of work is unknown (no bar, no ETA). unit names what is counted.
  Progress(std::string label, std::size_t total, std::string unit = "items");
  Progress(std::string label, std::size_t total, std::string unit, Options options);
  ~Progress();  // calls finish()

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void advance(std::size_t n = 1);
  // Prints the final line once (later calls do nothing).
  void finish();

  std::size_t done() const { return done_.load(); }
  std::size_t total() const { return total_; }

  // The text of the status line for `done` items after `seconds` (exposed for tests).
  std::string statusLine(std::size_t done, double seconds) const;

 private:
  void draw(bool final);

  std::string label_;
  std::size_t total_;
  std::string unit_;
  Options options_;
  bool terminal_;
  bool silent_;
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> finished_{false};
  std::mutex drawMutex_;
  double startSeconds_;
  double lastDrawSeconds_ = -1.0;
};

}  // namespace ira
