#include "accelcal/flip.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace accelcal {

namespace {

double degrees_of_sine(double sine) {
    return std::asin(std::clamp(sine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace

Result<FlipSolution> solve_flip(const std::optional<FlipPose>& pose1, const FlipPose& pose2) {
    if (!pose1) {
        return make_error(ErrorKind::usage,
                          "no pose 1 is recorded for this board: measure it first with "
                          "`flat --flip --pose 1`");
    }
    if (pose1->face != pose2.face) {
        return make_error(ErrorKind::procedure,
                          fmt::format("pose 1 had {} up and pose 2 has {}: the board is to turn "
                                      "about the vertical axis, the same face up",
                                      pose1->face.name(), pose2.face.name()));
    }
    const std::size_t up = index(pose2.face.axis);
    FlipSolution out;
    const Vec3 mean = 0.5 * (pose1->part_reading_g + pose2.part_reading_g);
    out.part_offset_g = mean - pose2.face.gravity();
    double lean_squared = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        if (i == up) {
            continue;
        }
        out.tilt_g[i] = 0.5 * (pose1->part_reading_g[i] - pose2.part_reading_g[i]);
        out.tilt_axis_deg[i] = degrees_of_sine(out.tilt_g[i]);
        lean_squared += out.tilt_g[i] * out.tilt_g[i];
    }
    out.tilt_deg = degrees_of_sine(std::sqrt(lean_squared));
    return out;
}

Vec3 flip_expected_g(const FlipSolution& solution, const FlipPose& pose) {
    return pose.part_reading_g - solution.part_offset_g;
}

}  // namespace accelcal
