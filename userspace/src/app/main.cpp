#include <csignal>

#include "app/cli.hpp"

namespace {

accelcal::CancelToken cancel_token;

extern "C" void on_interrupt(int) {
    cancel_token.cancel();
}

}  // namespace

int main(int argc, char** argv) {
    // Ctrl-C and a kill only raise a flag: the procedure then restores the device and exits.
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return accelcal::run_cli(argc, argv, cancel_token);
}
