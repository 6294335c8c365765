#include "device/fake_device.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "accelcal/conversions.hpp"

namespace accelcal {

FakeDevice::FakeDevice(int bits, unsigned seed) : bits_(bits), rng_(seed) {
    info_.id = "iio:device0";
    info_.name = fmt::format("fake{}", bits);
    info_.bus_address = "i2c-9/0x1c";
    info_.store_key = stable_store_key(info_);
    const double finest_counts = 1 << (bits - 2);  // 2 g range
    for (double range : {1.0, 2.0, 4.0}) {
        scales_.push_back(standard_gravity / (finest_counts / range));
    }
    range_index_ = 1;  // the user's 4 g, so the procedures must switch and restore
}

// As the driver answers settings changes while its buffer is enabled.
Error FakeDevice::busy() {
    return make_error(ErrorKind::device, "Device or resource busy (16)");
}

Result<std::optional<std::string>> FakeDevice::release_abandoned_buffer() {
    if (!buffer_left_enabled) {
        return std::optional<std::string>{};
    }
    if (!buffer_holder.empty()) {
        return make_error(ErrorKind::usage, "the buffer is in use by " + buffer_holder);
    }
    buffer_left_enabled = false;
    return std::optional<std::string>("the buffer was left enabled: disabled it");
}

Result<void> FakeDevice::set_scale(double scale) {
    if (buffer_left_enabled) {
        return busy();
    }
    for (std::size_t i = 0; i < scales_.size(); ++i) {
        if (std::fabs(scales_[i] - scale) < 1e-9) {
            if (low_noise_ && i == 2) {
                return make_error(ErrorKind::device, "8 g is not available with low noise");
            }
            range_index_ = i;
            return success();
        }
    }
    return make_error(ErrorKind::device, fmt::format("scale {} not available", scale));
}

Result<std::vector<double>> FakeDevice::sampling_frequency_available() {
    return std::vector<double>{800, 400, 200, 100, 50, 12.5, 6.25, 1.56};
}

Result<void> FakeDevice::set_sampling_frequency(double hz) {
    if (buffer_left_enabled) {
        return busy();
    }
    odr_ = hz;
    return success();
}

Result<std::vector<int>> FakeDevice::oversampling_ratio_available() {
    return std::vector<int>{2, 4, 16};
}

Result<void> FakeDevice::set_oversampling_ratio(int ratio) {
    if (buffer_left_enabled) {
        return busy();
    }
    oversampling_ = ratio;
    return success();
}

Result<void> FakeDevice::set_low_noise(bool enabled) {
    if (buffer_left_enabled) {
        return busy();
    }
    // The part limits LNOISE to 4 g and below.
    if (enabled && range_index_ == 2) {
        return make_error(ErrorKind::device, "low noise is not available at 8 g");
    }
    low_noise_ = enabled;
    return success();
}

Result<void> FakeDevice::set_calibbias(Axis axis, int lsb) {
    if (fail_calibbias_write_nth > 0 && --fail_calibbias_write_nth == 0) {
        return make_error(ErrorKind::device, "injected calibbias write failure");
    }
    if (lsb < off_register_min || lsb > off_register_max) {
        return make_error(ErrorKind::device, "calibbias out of range");
    }
    off_[index(axis)] = lsb;
    calibbias_history.push_back(off_);
    return success();
}

int FakeDevice::counts_per_g() const {
    return static_cast<int>(std::lround(standard_gravity / scales_[range_index_]));
}

Vec3 FakeDevice::true_offset_g() const {
    Vec3 out{};
    for (std::size_t i = 0; i < 3; ++i) {
        out[i] = physics.bias_g[i] + off_[i] * physics.off_step_g;
    }
    return out;
}

Triple FakeDevice::next_sample() {
    if (on_sample) {
        on_sample(samples_taken_, physics);
    }
    // LNOISE: 99 against 126 ug/sqrt(Hz), the facts' typical densities.
    std::normal_distribution<double> noise(0.0,
                                           physics.noise_g * (low_noise_ ? 99.0 / 126.0 : 1.0));
    const double wobble = physics.vibration_g * std::sin(static_cast<double>(samples_taken_) * 2.0 *
                                                         3.14159265358979 / 8.0);
    ++samples_taken_;
    const int cpg = counts_per_g();
    const int limit = 1 << (bits_ - 1);
    Triple counts{};
    for (std::size_t i = 0; i < 3; ++i) {
        double g = physics.gain[i] * physics.gravity_g[i] + physics.bias_g[i] +
                   off_[i] * physics.off_step_g + wobble + noise(rng_);
        for (std::size_t j = 0; j < 3; ++j) {
            g += j == i ? 0.0 : physics.cross[i][j] * physics.gravity_g[j];
        }
        const long c = std::lround(g * cpg);
        counts[i] = static_cast<int>(std::clamp<long>(c, -limit, limit - 1));
    }
    return counts;
}

Result<Triple> FakeDevice::raw() {
    return next_sample();
}

Result<void> FakeDevice::sample(std::size_t count, const SampleSink& sink) {
    for (std::size_t k = 0; k < count; ++k) {
        if (fail_sampling) {
            return make_error(ErrorKind::device, "injected sampling failure");
        }
        auto r = sink(next_sample());
        if (!r) {
            return r;
        }
    }
    return success();
}

}  // namespace accelcal
