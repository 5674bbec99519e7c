#include "io/interrupt.h"

#include <csignal>
#include <cstdlib>

namespace tribo::io {

namespace {
std::atomic<bool> interrupted{false};
std::atomic<int> signal_number{0};
extern "C" void on_stop_signal(int sig) {
    int none = 0;
    signal_number.compare_exchange_strong(none, sig);
    if (interrupted.exchange(true)) std::_Exit(128 + sig);
}
}  // namespace

const std::atomic<bool>& install_interrupt_handler() {
    static const bool installed = [] {
        struct sigaction sa {};
        sa.sa_handler = on_stop_signal;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESTART;  // a write in progress completes rather than failing with EINTR
        for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
        std::signal(SIGXFSZ, SIG_IGN);
        return true;
    }();
    (void)installed;
    return interrupted;
}

int interrupting_signal() { return signal_number.load(); }

void throw_if_interrupted(const std::string& what) {
    if (interrupted.load()) throw Interrupted(what);
}

}  // namespace tribo::io
