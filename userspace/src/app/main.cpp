#include <csignal>
#include <cstdio>
#include <exception>

#include "app/cli.hpp"

namespace {

accelcal::CancelToken cancel_token;

extern "C" void on_interrupt(int) {
    cancel_token.cancel();
}

}  // namespace

int main(int argc, char** argv) {
    // Ctrl-C, a kill and a closed terminal (SIGHUP) only raise a flag: the procedure then
    // restores the device and exits.
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGHUP, &action, nullptr);
    try {
        return accelcal::run_cli(argc, argv, cancel_token);
    } catch (const std::exception& e) {
        // Only a defect gets here (user errors are values); say so rather than abort.
        std::fprintf(stderr, "iio-accel-cal: internal error: %s\n", e.what());
        return accelcal::exit_device_error;
    }
}
