#pragma once
// Ctrl-C during a long run: the first SIGINT asks the run to stop after the current step and
// write what it has; a second one ends the program at once. The flag is the one process-wide
// state tribo has, because a signal handler can reach nothing else.
#include <atomic>

namespace tribo::app {
const std::atomic<bool>& install_interrupt_handler();
}
