// A buffer an earlier run left enabled. A program killed while it samples (SIGKILL, a
// closed terminal, a crashed station) cannot disable its buffer: the device stays in
// buffered mode and refuses every setting with EBUSY. Before a run touches the device,
// this finds who holds the device's character device; a buffer whose holder is gone is
// disabled, one a live program holds is refused with its name. Local devices only: the
// files are the kernel's sysfs and procfs, under roots a test can replace.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/result.hpp"

namespace accelcal {

struct BufferHolder {
    int pid = 0;
    std::string command;
};

struct SystemRoots {
    std::filesystem::path sysfs_devices = "/sys/bus/iio/devices";
    std::filesystem::path proc = "/proc";
    std::filesystem::path dev = "/dev";
};

// Processes other than `self_pid` with `/dev/<device_id>` open.
std::vector<BufferHolder> buffer_holders(const SystemRoots& roots, const std::string& device_id,
                                         int self_pid);

// Nothing to do: an empty note. A stale buffer disabled: a note that says so. A live
// holder: an error naming it, and nothing is changed.
Result<std::string> recover_stale_buffer(const SystemRoots& roots, const std::string& device_id,
                                         int self_pid);

}  // namespace accelcal
