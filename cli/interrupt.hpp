#pragma once
// Interruption by Ctrl-C (SIGINT) or by a batch system (SIGTERM, what Slurm
// and `timeout` send): the first signal only raises a flag, which the verbs
// poll to stop cleanly, keep the runs already stored and write no result
// that reads as an answer; a second signal ends the process at once. The
// flag is the one piece of process-wide state, as a signal handler needs.
#include <string>

namespace triaxcal::cli {

// Installs the handlers for SIGINT and SIGTERM (idempotent).
void install_interrupt_handler();
// True once SIGINT or SIGTERM has arrived.
bool interrupted();
// The signal that interrupted the process (SIGINT or SIGTERM), 0 if none.
int interrupting_signal();
// The shell's convention for a process ended by signal s: 128 + s, so 130
// after SIGINT and 143 after SIGTERM (130 when no signal has arrived, for a
// cancellation seen before the flag is read).
int interrupted_exit_status();
// Ends the verb (ExitWith, the exit status above) when a signal has arrived.
// Called before anything that would store or write a conclusion.
void stop_if_interrupted(const std::string& message);

}  // namespace triaxcal::cli
