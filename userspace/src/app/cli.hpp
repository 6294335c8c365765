#pragma once

#include "app/cancel.hpp"

namespace accelcal {

// Exit codes, as documented in the man page.
enum ExitCode : int {
    exit_pass = 0,
    exit_limits_failed = 1,  // measured, and the board failed: a limit, its reach, its noise
    exit_usage = 2,
    exit_device_error = 3,
    // Moving board, wrong face, timeout, interrupted, a zero pose out of range; a board out
    // of range is a measured failure, exit_limits_failed.
    exit_procedure_failed = 4,
    exit_store_error = 5,
};

int run_cli(int argc, char** argv, const CancelToken& cancel);

}  // namespace accelcal
