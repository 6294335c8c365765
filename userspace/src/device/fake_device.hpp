// A simulated accelerometer for the unit tests: a part with a bias, gain, orientation and
// noise, OFF registers that shift its output, and faults to inject.
#pragma once

#include <array>
#include <optional>
#include <random>
#include <vector>

#include "device/device.hpp"

namespace accelcal {

class FakeDevice : public AccelDevice {
  public:
    struct Physics {
        Vec3 bias_g{};
        Vec3 gain{1.0, 1.0, 1.0};
        // cross[i][j]: the share of gravity along axis j that axis i reads (i != j)
        std::array<Vec3, 3> cross{};
        Vec3 gravity_g{0.0, 0.0, 1.0};
        double noise_g = 0.001;
        double vibration_g = 0.0;         // amplitude of a sinusoid of 8 samples' period
        double off_step_g = 1.0 / 512.0;  // what one OFF LSB adds; 1/512 g on a real part
    };

    // `bits` 14, 12 or 10: the MMA8451Q, 8452Q or 8453Q.
    explicit FakeDevice(int bits = 14, unsigned seed = 1);

    Physics physics;
    // Called before each sample with the number of samples taken so far: lets a test turn
    // the board while a procedure waits.
    std::function<void(std::size_t, Physics&)> on_sample;
    // The Nth set_calibbias from now fails (1 = the next); 0 disables.
    int fail_calibbias_write_nth = 0;
    bool fail_sampling = false;
    // A buffer a killed program left enabled, and the live program holding it, if any.
    bool buffer_left_enabled = false;
    std::string buffer_holder;
    std::vector<Triple> calibbias_history;  // register contents after each write

    const DeviceInfo& info() const override { return info_; }
    Result<double> scale() override { return scales_[range_index_]; }
    Result<std::vector<double>> scale_available() override { return scales_; }
    Result<void> set_scale(double scale) override;
    Result<double> sampling_frequency() override { return odr_; }
    Result<std::vector<double>> sampling_frequency_available() override;
    Result<void> set_sampling_frequency(double hz) override;
    bool has_oversampling() override { return true; }
    Result<int> oversampling_ratio() override { return oversampling_; }
    Result<std::vector<int>> oversampling_ratio_available() override;
    Result<void> set_oversampling_ratio(int ratio) override;
    bool has_low_noise() override { return true; }
    Result<bool> low_noise() override { return low_noise_; }
    Result<void> set_low_noise(bool enabled) override;
    Result<Triple> calibbias() override { return off_; }
    Result<void> set_calibbias(Axis axis, int lsb) override;
    Result<Triple> raw() override;
    Result<void> sample(std::size_t count, const SampleSink& sink) override;
    SamplingPath sampling_path() const override { return SamplingPath::buffer; }
    Result<std::optional<std::string>> release_abandoned_buffer() override;

    int counts_per_g() const;
    // The 0 g offset left with the registers applied, as the chip model reports it.
    Vec3 true_offset_g() const;
    std::size_t samples_taken() const { return samples_taken_; }

  private:
    Triple next_sample();
    static Error busy();

    DeviceInfo info_;
    int bits_;
    std::vector<double> scales_;
    std::size_t range_index_ = 0;
    double odr_ = 50.0;
    int oversampling_ = 4;
    bool low_noise_ = false;
    Triple off_{};
    std::size_t samples_taken_ = 0;
    std::mt19937 rng_;
};

}  // namespace accelcal
