#pragma once

#include "app/cancel.hpp"

namespace accelcal {

// Exit codes, as documented in the man page.
enum ExitCode : int {
    exit_pass = 0,
    exit_limits_failed = 1,
    exit_usage = 2,
    exit_device_error = 3,
    exit_procedure_failed = 4,  // moving board, wrong face, timeout, interrupted, out of range
    exit_store_error = 5,
};

int run_cli(int argc, char** argv, const CancelToken& cancel);

}  // namespace accelcal
