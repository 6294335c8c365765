// Guards that put a device back as it was found unless the procedure completes.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "device/device.hpp"

namespace accelcal {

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
    SettingsGuard(AccelDevice& device, double scale, double odr, std::optional<int> oversampling,
                  std::optional<bool> low_noise)
        : device_(&device),
          scale_(scale),
          odr_(odr),
          oversampling_(oversampling),
          low_noise_(low_noise) {}

    AccelDevice* device_;
    double scale_;
    double odr_;
    std::optional<int> oversampling_;
    std::optional<bool> low_noise_;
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
