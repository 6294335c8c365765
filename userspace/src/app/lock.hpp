// One run per device at a time: an flock on a file named after the device's store key.
#pragma once

#include <filesystem>
#include <string>

#include "accelcal/result.hpp"

namespace accelcal {

class DeviceLock {
  public:
    static Result<DeviceLock> acquire(const std::filesystem::path& directory,
                                      const std::string& key);
    DeviceLock(DeviceLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
    DeviceLock& operator=(DeviceLock&&) = delete;
    DeviceLock(const DeviceLock&) = delete;
    ~DeviceLock();

  private:
    explicit DeviceLock(int fd) : fd_(fd) {}
    int fd_;
};

}  // namespace accelcal
