#include "accelcal/stats.hpp"

#include <algorithm>
#include <cmath>

namespace accelcal {

void SampleStats::add(const Vec3& sample) {
    if (count_ > 0) {
        for (std::size_t i = 0; i < 3; ++i) {
            sum_step_squares_[i] += (sample[i] - last_[i]) * (sample[i] - last_[i]);
        }
        ++steps_;
    }
    last_ = sample;
    ++count_;
    for (std::size_t i = 0; i < 3; ++i) {
        const double delta = sample[i] - mean_[i];
        mean_[i] += delta / static_cast<double>(count_);
        sum_squares_[i] += delta * (sample[i] - mean_[i]);
    }
}

void SampleStats::merge(const SampleStats& other) {
    if (other.count_ == 0) {
        return;
    }
    const double n_a = static_cast<double>(count_);
    const double n_b = static_cast<double>(other.count_);
    const double n = n_a + n_b;
    for (std::size_t i = 0; i < 3; ++i) {
        const double delta = other.mean_[i] - mean_[i];
        mean_[i] += delta * n_b / n;
        sum_squares_[i] += other.sum_squares_[i] + delta * delta * n_a * n_b / n;
    }
    count_ += other.count_;
    for (std::size_t i = 0; i < 3; ++i) {
        sum_step_squares_[i] += other.sum_step_squares_[i];
    }
    steps_ += other.steps_;
    last_ = other.last_;
}

Vec3 SampleStats::stddev() const {
    if (count_ < 2) {
        return {0.0, 0.0, 0.0};
    }
    Vec3 out{};
    for (std::size_t i = 0; i < 3; ++i) {
        out[i] = std::sqrt(sum_squares_[i] / static_cast<double>(count_ - 1));
    }
    return out;
}

Vec3 SampleStats::successive_ratio() const {
    Vec3 out{2.0, 2.0, 2.0};
    if (steps_ == 0 || count_ < 2) {
        return out;
    }
    for (std::size_t i = 0; i < 3; ++i) {
        const double variance = sum_squares_[i] / static_cast<double>(count_ - 1);
        if (variance > 0.0) {
            out[i] = sum_step_squares_[i] / static_cast<double>(steps_) / variance;
        }
    }
    return out;
}

double SampleStats::max_stddev() const {
    const Vec3 s = stddev();
    return std::max({s[0], s[1], s[2]});
}

std::size_t samples_for_noise(double sigma_g, double target_g, double sigmas,
                              std::size_t min_samples, std::size_t max_samples) {
    if (!(target_g > 0.0) || !std::isfinite(sigma_g)) {
        return max_samples;
    }
    const double needed = std::ceil(std::pow(sigmas * sigma_g / target_g, 2.0));
    if (needed >= static_cast<double>(max_samples)) {
        return max_samples;
    }
    return std::max(min_samples, static_cast<std::size_t>(needed));
}

}  // namespace accelcal
