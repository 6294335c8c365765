#include "accelcal/offset_estimate.hpp"

#include <cmath>

#include "accelcal/conversions.hpp"
#include "accelcal/solvers.hpp"

namespace accelcal {

namespace {

// Four standard errors: a false disagreement costs one longer re-measurement, a missed
// one a wrong register, so the test leans towards agreeing only at 6e-5 per axis.
constexpr double agreement_sigmas = 4.0;

}  // namespace

OffsetEstimate::OffsetEstimate(const Vec3& offset_g, const Triple& registers, std::size_t samples)
    : part_offset_g_(remove_register_offset(offset_g, registers)), samples_(samples) {}

Vec3 OffsetEstimate::residual_with(const Triple& registers) const {
    Vec3 out = part_offset_g_;
    for (std::size_t i = 0; i < 3; ++i) {
        out[i] += registers[i] / off_lsb_per_g;
    }
    return out;
}

Agreement OffsetEstimate::agreement(const Vec3& offset_g, const Triple& registers,
                                    std::size_t samples, double noise_g, double quantum_g) const {
    Agreement out;
    const double n_old = static_cast<double>(samples_ ? samples_ : 1);
    const double n_new = static_cast<double>(samples ? samples : 1);
    out.tolerance_g = agreement_sigmas * noise_g * std::sqrt(1.0 / n_old + 1.0 / n_new);
    // Under half a count of noise, averages no longer dither between counts: each may sit
    // a whole count from the truth.
    if (noise_g < 0.5 * quantum_g) {
        out.tolerance_g += quantum_g;
    }
    const Vec3 predicted = residual_with(registers);
    for (std::size_t i = 0; i < 3; ++i) {
        out.difference_g[i] = offset_g[i] - predicted[i];
        if (!(std::fabs(out.difference_g[i]) <= out.tolerance_g)) {
            out.agrees = false;
        }
    }
    return out;
}

void OffsetEstimate::absorb(const Vec3& offset_g, const Triple& registers, std::size_t samples) {
    const Vec3 part = remove_register_offset(offset_g, registers);
    const double n_old = static_cast<double>(samples_);
    const double n_new = static_cast<double>(samples);
    if (n_old + n_new <= 0.0) {
        return;
    }
    for (std::size_t i = 0; i < 3; ++i) {
        part_offset_g_[i] = (n_old * part_offset_g_[i] + n_new * part[i]) / (n_old + n_new);
    }
    samples_ += samples;
}

}  // namespace accelcal
