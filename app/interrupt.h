#pragma once
// SIGINT and SIGTERM during `run` and `radiate`. While the solver computes, the first
// signal only sets the cancel flag: the assembly stops after the pairs in
// flight and `run` reports what was done, writing nothing. While the result
// is being written, the handler removes the temporary file and ends the
// process at once (io/interrupt_safe_file.h): the destination is never
// touched. A second signal ends the process at once.
#include "solver/cancellation.h"

namespace vfs::app {

void install_interrupt_handlers();

// Non-zero (the signal number) once SIGINT or SIGTERM arrived.
const CancelFlag& interrupt_flag();

// "SIGINT", "SIGTERM".
const char* signal_name(int signo);

}  // namespace vfs::app
