#include "app/safety.hpp"

#include <array>
#include <thread>

#include <fmt/format.h>

namespace accelcal {

Result<DeviceSettings> read_settings(AccelDevice& device) {
    DeviceSettings settings;
    auto scale = device.scale();
    if (!scale) {
        return scale.error();
    }
    settings.scale = *scale;
    auto odr = device.sampling_frequency();
    if (!odr) {
        return odr.error();
    }
    settings.odr = *odr;
    if (device.has_oversampling()) {
        auto ratio = device.oversampling_ratio();
        if (!ratio) {
            return ratio.error();
        }
        settings.oversampling = *ratio;
    }
    if (device.has_low_noise()) {
        auto enabled = device.low_noise();
        if (!enabled) {
            return enabled.error();
        }
        settings.low_noise = *enabled;
    }
    return settings;
}

Result<void> apply_settings(AccelDevice& device, const DeviceSettings& settings) {
    // Each setting is retried until it sticks or the patience runs out, like the
    // calibbias: a fault that ended the procedure may still be on the bus.
    const auto deadline = std::chrono::steady_clock::now() + CalibbiasGuard::rollback_patience;
    std::array<bool, 4> done{false, false, !settings.oversampling.has_value(),
                             !settings.low_noise.has_value()};
    std::optional<Error> last;
    while (true) {
        auto attempt = [&](bool& flag, Result<void> r) {
            flag = r.ok();
            if (!r) {
                last = r.error();
            }
        };
        // LNOISE first: the procedure left the part at 2 g, where either LNOISE state is
        // valid, and the user's 8 g needs it off before the scale changes.
        if (!done[3]) {
            attempt(done[3], device.set_low_noise(*settings.low_noise));
        }
        if (!done[0]) {
            attempt(done[0], device.set_scale(settings.scale));
        }
        if (!done[1]) {
            attempt(done[1], device.set_sampling_frequency(settings.odr));
        }
        if (!done[2]) {
            attempt(done[2], device.set_oversampling_ratio(*settings.oversampling));
        }
        if (done[0] && done[1] && done[2] && done[3]) {
            return success();
        }
        if (std::chrono::steady_clock::now() >= deadline) {
            return make_error(last->kind, "restoring the device's settings: " + last->message);
        }
        std::this_thread::sleep_for(CalibbiasGuard::rollback_retry_interval);
    }
}

Result<SettingsGuard> SettingsGuard::capture(AccelDevice& device) {
    auto settings = read_settings(device);
    if (!settings) {
        return settings.error();
    }
    return SettingsGuard(device, *settings);
}

SettingsGuard::SettingsGuard(SettingsGuard&& other) noexcept
    : device_(other.device_), as_found_(other.as_found_), restored_(other.restored_) {
    other.restored_ = true;
}

SettingsGuard::~SettingsGuard() {
    (void)restore();
}

Result<void> SettingsGuard::restore() {
    if (restored_) {
        return success();
    }
    restored_ = true;
    return apply_settings(*device_, as_found_);
}

Result<CalibbiasGuard> CalibbiasGuard::capture(AccelDevice& device) {
    auto as_found = device.calibbias();
    if (!as_found) {
        return make_error(as_found.error().kind,
                          "reading the as-found calibbias: " + as_found.error().message);
    }
    return CalibbiasGuard(device, *as_found);
}

CalibbiasGuard::CalibbiasGuard(CalibbiasGuard&& other) noexcept
    : device_(other.device_),
      as_found_(other.as_found_),
      written_(other.written_),
      rewrote_(other.rewrote_),
      committed_(other.committed_) {
    other.committed_ = true;
}

CalibbiasGuard::~CalibbiasGuard() {
    (void)rollback();
}

Result<void> CalibbiasGuard::write(const Triple& lsb) {
    written_ = true;
    for (Axis axis : all_axes) {
        if (auto r = device_->set_calibbias(axis, lsb[index(axis)]); !r) {
            return r;
        }
    }
    return success();
}

Result<void> CalibbiasGuard::rollback() {
    if (committed_) {
        return success();
    }
    if (!written_) {
        // Nothing written by us; a driver that re-initialised the part after a bus fault
        // may still have lost the values, so put them back only if they differ.
        auto now = device_->calibbias();
        if (!now || *now == as_found_) {
            return success();
        }
        written_ = true;
    }
    rewrote_ = true;
    // The fault that ended the procedure may last a while (a stuck bus, a brown-out):
    // keep trying, axis by axis, rather than leave the board half-calibrated.
    const auto deadline = std::chrono::steady_clock::now() + rollback_patience;
    std::array<bool, 3> restored{false, false, false};
    std::optional<Error> last;
    while (true) {
        for (Axis axis : all_axes) {
            if (restored[index(axis)]) {
                continue;
            }
            auto r = device_->set_calibbias(axis, as_found_[index(axis)]);
            restored[index(axis)] = r.ok();
            if (!r) {
                last = r.error();
            }
        }
        if (restored[0] && restored[1] && restored[2]) {
            written_ = false;
            return success();
        }
        if (std::chrono::steady_clock::now() >= deadline) {
            return make_error(last->kind, "restoring the as-found calibbias: " + last->message);
        }
        std::this_thread::sleep_for(rollback_retry_interval);
    }
}

Error with_cleanup(Error primary, const Result<void>& cleanup, std::string_view cleanup_name) {
    if (cleanup) {
        primary.message += fmt::format("; {}: done", cleanup_name);
    } else {
        primary.message += fmt::format("; {}: FAILED: {}", cleanup_name, cleanup.error().message);
    }
    return primary;
}

}  // namespace accelcal
