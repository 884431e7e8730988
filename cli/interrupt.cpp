#include "cli/interrupt.hpp"

#include <csignal>

#include "cli/exit_status.hpp"

namespace triaxcal::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;

// Async-signal-safe: stores the signal; a second one restores the default
// action and re-raises it, so a user can always force a stop.
extern "C" void on_signal(int sig) {
  if (g_signal != 0) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal = sig;
}

}  // namespace

void install_interrupt_handler() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a system call in flight (a database write) completes
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interrupted() { return g_signal != 0; }

int interrupting_signal() { return static_cast<int>(g_signal); }

int interrupted_exit_status() { return 128 + (g_signal != 0 ? static_cast<int>(g_signal) : SIGINT); }

void stop_if_interrupted(const std::string& message) {
  if (interrupted()) throw ExitWith(interrupted_exit_status(), message);
}

}  // namespace triaxcal::cli
