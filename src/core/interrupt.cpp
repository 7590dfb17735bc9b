#include "core/interrupt.h"

#include <csignal>
#include <cstdlib>

namespace gsph {

namespace {
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int signal_number) {
  if (g_signal != 0) std::_Exit(128 + signal_number);  // second signal: the user insists
  g_signal = signal_number;
}
}  // namespace

void install_interrupt_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupt_requested() { return g_signal != 0; }
int interrupt_signal() { return g_signal; }
void request_interrupt_for_testing(int signal_number) { g_signal = signal_number; }
void clear_interrupt() { g_signal = 0; }

}  // namespace gsph
