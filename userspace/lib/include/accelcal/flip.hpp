// Flat in two poses, the second turned 180 degrees about the vertical axis.
//
// A table tilted by a small angle adds g sin(angle) to each horizontal axis's reading; the
// turn reverses the board's horizontal axes against the table, so the tilt changes sign
// between the poses and cancels in their mean. What the part itself adds does not change
// sign: its offset, and the cross-axis coupling of the vertical g into the horizontal axes,
// stay in the mean, as in one-pose flat, whose target is the reading of the board lying
// exactly level. The vertical axis is the mean of both poses too.
#pragma once

#include <optional>

#include "accelcal/result.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

// One pose's average with the OFF registers taken out, and the face that was up.
struct FlipPose {
    Face face{Axis::z, +1};
    Vec3 part_reading_g{};
};

struct FlipSolution {
    // The level reading less the face's 1 g: what flat takes as offset, registers out.
    Vec3 part_offset_g{};
    // Half the change between the poses on each horizontal axis: the table's tilt in pose
    // 1, in g (sine of the angle); 0 on the vertical axis.
    Vec3 tilt_g{};
    // The same per axis in degrees, and the whole lean off level.
    Vec3 tilt_axis_deg{};
    double tilt_deg = 0.0;
};

// Refuses a missing pose 1 and poses with different faces up.
Result<FlipSolution> solve_flip(const std::optional<FlipPose>& pose1, const FlipPose& pose2);

// What a pose reads apart from the offset: its own average less the flip's offset, so the
// check after the write predicts that pose's reading, tilt and all.
Vec3 flip_expected_g(const FlipSolution& solution, const FlipPose& pose);

}  // namespace accelcal
