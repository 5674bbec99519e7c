#include "app/interrupt.h"

#include <csignal>
#include <cstdlib>

namespace tribo::app {

namespace {
std::atomic<bool> interrupted{false};
extern "C" void on_sigint(int) {
    if (interrupted.exchange(true)) std::_Exit(130);
}
}  // namespace

const std::atomic<bool>& install_interrupt_handler() {
    std::signal(SIGINT, on_sigint);
    return interrupted;
}

}  // namespace tribo::app
