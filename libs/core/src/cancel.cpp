#include "ira/core/cancel.h"

#include <csignal>
#include <cstdlib>
#include <unistd.h>

#include <atomic>

namespace ira {
namespace {

std::atomic<int> gInterrupts{0};

extern "C" void onInterrupt(int signal) {
  if (gInterrupts.fetch_add(1) >= 1) {
    // Second interrupt: the user wants out now.
    std::_Exit(128 + signal);
  }
  static const char message[] = "\nira: interrupted; finishing the current step (Ctrl-C again to abort)\n";
  [[maybe_unused]] auto written = ::write(2, message, sizeof(message) - 1);
}

}  // namespace

void installInterruptHandler() {
  static std::atomic<bool> installed{false};
  if (installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool cancelRequested() { return gInterrupts.load(std::memory_order_relaxed) > 0; }
void requestCancel() { gInterrupts.store(1); }
void clearCancel() { gInterrupts.store(0); }

}  // namespace ira
