#pragma once
// Cooperative cancellation. The CLI installs a SIGINT/SIGTERM handler; long stages poll
// cancelRequested() between units of work, finish or discard the unit in hand, keep what is done,
// and return Error::cancelled(). A second Ctrl-C ends the process at once.

namespace ira {

// Installs the handler once per process (idempotent).
void installInterruptHandler();

// True after Ctrl-C (or requestCancel()).
bool cancelRequested();

void requestCancel();
void clearCancel();

}  // namespace ira
