// Running mean and spread of three-axis samples (Welford's method: stable for long runs).
#pragma once

#include <cstddef>

#include "accelcal/vec3.hpp"

namespace accelcal {

struct WindowStats {
    Vec3 mean{};
    Vec3 stddev{};
    std::size_t count = 0;
    // Mean squared step between successive samples over the variance (von Neumann's ratio):
    // about 2 for white noise, well under 1 for a vibration slower than a few samples.
    Vec3 successive_ratio{2.0, 2.0, 2.0};
};

class SampleStats {
  public:
    void add(const Vec3& sample);
    // Folds in another run of samples as if they had been added one by one.
    void merge(const SampleStats& other);
    std::size_t count() const { return count_; }
    Vec3 mean() const { return mean_; }
    Vec3 stddev() const;
    double max_stddev() const;
    Vec3 successive_ratio() const;
    WindowStats window() const { return {mean(), stddev(), count_, successive_ratio()}; }

  private:
    std::size_t count_ = 0;
    Vec3 mean_{};
    Vec3 sum_squares_{};
    // Steps between successive samples; a merge does not add the step across the seam.
    Vec3 last_{};
    Vec3 sum_step_squares_{};
    std::size_t steps_ = 0;
};

// Samples needed so that noise `sigma_g` contributes at most `target_g` at `sigmas` sigma to the
// mean, clamped to [min_samples, max_samples].
std::size_t samples_for_noise(double sigma_g, double target_g, double sigmas,
                              std::size_t min_samples, std::size_t max_samples);

}  // namespace accelcal
