#include "app/runner/interrupt.hpp"

#include <csignal>
#include <initializer_list>

namespace pushsim::app {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void recordSignal(int signal) { g_signal = signal; }

}  // namespace

void installInterruptHandlers() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, recordSignal);
}

int interruptSignal() { return static_cast<int>(g_signal); }

void clearInterrupt() { g_signal = 0; }

int interruptExitCode(int signal) { return 128 + signal; }

}  // namespace pushsim::app
