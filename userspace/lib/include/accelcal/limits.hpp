// Pass/fail limits for a calibrated board and their evaluation.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/result.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

struct Limits {
    double max_offset_mg = 200.0;            // as-found 0 g offset magnitude, registers aside
    double max_sensitivity_error_pct = 5.0;  // |sensitivity - 1|, six-position only
    double max_noise_mg = 10.0;              // per-sample RMS noise
    double max_residual_mg = 1.5;            // 0 g offset left after calibration
    // flat: what it takes as offset on the horizontal axes, registers aside. A table's tilt
    // is in it too (0.1 degree is 1.75 mg); by default the register's reach, no tighter.
    double max_horizontal_offset_mg = 250.0;
    // flat --flip: the table's lean off level that the two poses found.
    double max_tilt_deg = 5.0;
};

// A JSON object with any of: offset_mg, sensitivity_error_pct, noise_mg, residual_mg,
// horizontal_offset_mg, tilt_deg.
// Unknown keys, non-numbers and non-positive limits are refused.
Result<Limits> parse_limits(std::string_view json_text);

struct LimitCheck {
    std::string name;
    double value = 0.0;
    double limit = 0.0;
    bool pass = false;
};

struct Measurements {
    Vec3 offset_g{};
    Vec3 noise_g{};
    std::optional<Vec3> residual_g;
    std::optional<Vec3> sensitivity;
    // flat only: the largest horizontal axis of offset_g, and flip's table tilt.
    std::optional<double> horizontal_offset_g = std::nullopt;
    std::optional<double> tilt_deg = std::nullopt;
};

std::vector<LimitCheck> check_limits(const Measurements& measured, const Limits& limits);

// Whether the registers can hold `correction_g`, as a check: the axis furthest past its end,
// in mg, against the register's end on that side widened by the half LSB rounding allows
// (+249.02 and -250.98 mg).
LimitCheck register_reach_check(const Vec3& correction_g);

bool all_pass(const std::vector<LimitCheck>& checks);

}  // namespace accelcal
