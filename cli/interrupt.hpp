#pragma once
// Ctrl-C handling: the first SIGINT (or SIGTERM) only raises a flag, which
// long-running verbs poll to stop cleanly and keep what is stored. The flag
// is the one piece of process-wide state, as a signal handler needs.
namespace triaxcal::cli {

// Installs the handlers (idempotent).
void install_interrupt_handler();
// True once SIGINT or SIGTERM has arrived.
bool interrupted();

}  // namespace triaxcal::cli
