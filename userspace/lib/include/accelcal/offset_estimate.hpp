// The part's own 0 g offset, estimated from every average taken during one procedure.
//
// The OFF registers add exactly 1/512 g per LSB, so an average taken before a write
// still says what the part reads after it. A re-measurement therefore need not be as
// long as the first one: it checks that the write did what the arithmetic expects and
// adds its samples to the estimate, instead of replacing a good average with a short one.
#pragma once

#include <cstddef>

#include "accelcal/vec3.hpp"

namespace accelcal {

struct Agreement {
    bool agrees = true;
    Vec3 difference_g{};   // measured minus predicted offset, per axis
    double tolerance_g{};  // the largest difference noise explains
};

class OffsetEstimate {
  public:
    // `offset_g` was measured with `registers` applied, as the mean of `samples` samples.
    OffsetEstimate(const Vec3& offset_g, const Triple& registers, std::size_t samples);

    // The offset the output shows with `registers` applied.
    Vec3 residual_with(const Triple& registers) const;

    // Whether a new measurement taken with `registers` fits this estimate, given the
    // per-sample noise and the output's count size.
    Agreement agreement(const Vec3& offset_g, const Triple& registers, std::size_t samples,
                        double noise_g, double quantum_g) const;

    // Adds a measurement taken with `registers`, weighted by its sample count.
    void absorb(const Vec3& offset_g, const Triple& registers, std::size_t samples);

    Vec3 part_offset_g() const { return part_offset_g_; }
    std::size_t samples() const { return samples_; }

  private:
    Vec3 part_offset_g_{};
    std::size_t samples_ = 0;
};

}  // namespace accelcal
