// Guards that put a device back as it was found unless the procedure completes.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "accelcal/store_format.hpp"
#include "device/device.hpp"

namespace accelcal {

// The device's ODR, range, oversampling and LNOISE as they are now.
Result<DeviceSettings> read_settings(AccelDevice& device);
// Writes `settings` back, each one retried until it sticks or the rollback patience ends.
Result<void> apply_settings(AccelDevice& device, const DeviceSettings& settings);

// The device's ODR, range and oversampling mode, restored when the guard ends.
class SettingsGuard {
  public:
    static Result<SettingsGuard> capture(AccelDevice& device);
    SettingsGuard(SettingsGuard&& other) noexcept;
    SettingsGuard& operator=(SettingsGuard&&) = delete;
    SettingsGuard(const SettingsGuard&) = delete;
    ~SettingsGuard();

    Result<void> restore();

  private:
    SettingsGuard(AccelDevice& device, DeviceSettings as_found)
        : device_(&device), as_found_(as_found) {}

    AccelDevice* device_;
    DeviceSettings as_found_;
    bool restored_ = false;
};

// The as-found calibbias, written back unless commit() is called.
class CalibbiasGuard {
  public:
    // A fault that ended the procedure may outlast it briefly; restoring keeps trying.
    static constexpr std::chrono::milliseconds rollback_patience{10000};
    static constexpr std::chrono::milliseconds rollback_retry_interval{100};

    static Result<CalibbiasGuard> capture(AccelDevice& device);
    CalibbiasGuard(CalibbiasGuard&& other) noexcept;
    CalibbiasGuard& operator=(CalibbiasGuard&&) = delete;
    CalibbiasGuard(const CalibbiasGuard&) = delete;
    ~CalibbiasGuard();

    const Triple& as_found() const { return as_found_; }
    bool written() const { return written_; }
    // Whether a rollback wrote the registers.
    bool rewrote() const { return rewrote_; }
    Result<void> write(const Triple& lsb);
    void commit() { committed_ = true; }
    Result<void> rollback();

  private:
    CalibbiasGuard(AccelDevice& device, Triple as_found) : device_(&device), as_found_(as_found) {}

    AccelDevice* device_;
    Triple as_found_;
    bool written_ = false;
    bool rewrote_ = false;
    bool committed_ = false;
};

// Keeps the first error and appends the outcome of a cleanup step to it.
Error with_cleanup(Error primary, const Result<void>& cleanup, std::string_view cleanup_name);

}  // namespace accelcal
