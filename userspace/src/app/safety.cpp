#include "app/safety.hpp"

#include <fmt/format.h>

namespace accelcal {

Result<SettingsGuard> SettingsGuard::capture(AccelDevice& device) {
    auto scale = device.scale();
    if (!scale) {
        return scale.error();
    }
    auto odr = device.sampling_frequency();
    if (!odr) {
        return odr.error();
    }
    std::optional<int> oversampling;
    if (device.has_oversampling()) {
        auto ratio = device.oversampling_ratio();
        if (!ratio) {
            return ratio.error();
        }
        oversampling = *ratio;
    }
    return SettingsGuard(device, *scale, *odr, oversampling);
}

SettingsGuard::SettingsGuard(SettingsGuard&& other) noexcept
    : device_(other.device_),
      scale_(other.scale_),
      odr_(other.odr_),
      oversampling_(other.oversampling_),
      restored_(other.restored_) {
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
    // Every setting is attempted even when one fails; the first failure is reported.
    std::optional<Error> first;
    if (auto r = device_->set_scale(scale_); !r && !first) {
        first = r.error();
    }
    if (auto r = device_->set_sampling_frequency(odr_); !r && !first) {
        first = r.error();
    }
    if (oversampling_) {
        if (auto r = device_->set_oversampling_ratio(*oversampling_); !r && !first) {
            first = r.error();
        }
    }
    if (first) {
        return make_error(first->kind, "restoring the device's settings: " + first->message);
    }
    return success();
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
    if (committed_ || !written_) {
        return success();
    }
    std::optional<Error> first;
    for (Axis axis : all_axes) {
        if (auto r = device_->set_calibbias(axis, as_found_[index(axis)]); !r && !first) {
            first = r.error();
        }
    }
    if (first) {
        return make_error(first->kind, "restoring the as-found calibbias: " + first->message);
    }
    written_ = false;
    return success();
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
