#pragma once
// SIGINT, SIGTERM and SIGHUP as a request to stop: the handler only records the signal, and the
// loops that run a simulation (a headless run, a sweep's cases) look at it between ticks or
// cases, stop there and finish what they write (log.csv up to that tick, summary.json with
// status "interrupted", the video closed so that it plays). The command then exits with
// 128 + the signal (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP), as a shell does.

namespace pushsim::app {

/// Installs the handlers (idempotent). The GUI does not: its window has its own way to quit.
void installInterruptHandlers();

/// The signal that asked to stop, 0 if none has.
int interruptSignal();

/// Forgets a request (tests).
void clearInterrupt();

/// The exit code for an interruption by `signal`: 128 + signal.
int interruptExitCode(int signal);

}  // namespace pushsim::app
