// SIGINT/SIGTERM during a long run: the handler only raises a flag; the run loop checks it after
// each step, writes a checkpoint and stops cleanly, so nothing already written is lost.
#pragma once

namespace gsph {

// Installs the handlers (idempotent). A second signal while stopping ends the process at once.
void install_interrupt_handlers();
bool interrupt_requested();
int interrupt_signal();  // the signal number that was received (0 if none)
// Tests: raise or clear the flag without a signal.
void request_interrupt_for_testing(int signal_number);
void clear_interrupt();

}  // namespace gsph
