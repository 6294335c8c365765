// Where the procedures read the time: a test runs their deadlines and message rates on the
// samples it feeds, without sleeping.
#pragma once

#include <chrono>
#include <functional>

namespace accelcal {

using Clock = std::function<std::chrono::steady_clock::time_point()>;

inline std::chrono::steady_clock::time_point wall_clock() {
    return std::chrono::steady_clock::now();
}

}  // namespace accelcal
