// Finding a local IIO buffer left enabled by a program that no longer exists. Plain sysfs
// and procfs: no libiio, so a libiio port leaves this file alone.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/result.hpp"

namespace accelcal {

struct BufferHolder {
    int pid = 0;
    std::string command;
};

// The processes other than this one with the device node open, from /proc/*/fd.
std::vector<BufferHolder> processes_holding(const std::filesystem::path& node,
                                            const std::filesystem::path& proc = "/proc");

// For IIO device `id` ("iio:device0"): nothing when its buffer is off (or it has none),
// a note when it was on with no holder and is now off, an error naming a live holder.
Result<std::optional<std::string>> release_abandoned_local_buffer(
    const std::string& id, const std::filesystem::path& sysfs = "/sys/bus/iio/devices",
    const std::filesystem::path& dev = "/dev", const std::filesystem::path& proc = "/proc");

}  // namespace accelcal
