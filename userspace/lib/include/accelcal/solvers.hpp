// AN4069's offset solvers and a least-squares fit of the full linear sensor model.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "accelcal/result.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

constexpr std::size_t face_index(const Face& face) {
    return 2 * index(face.axis) + (face.sign < 0 ? 1 : 0);
}

// The 0 g offset the part shows apart from its OFF registers: measured - gravity - OFF.
Vec3 remove_register_offset(const Vec3& measured_g, const Triple& off_lsb);

// What the registers must add in all to null `offset_g`, the offset seen with `current_lsb`
// applied: the total, not a step, so a range check covers what they would finally hold.
Vec3 correction_nulling(const Vec3& offset_g, const Triple& current_lsb);

// New OFF register values (total, not a delta) that null `offset_g`, the offset seen with
// `current_lsb` applied. Rounded to nearest; out-of-range axes are refused.
Result<Triple> registers_nulling(const Vec3& offset_g, const Triple& current_lsb);

// Flat method: the board lies with `face` up; everything but gravity is offset.
Vec3 flat_offset(const Vec3& mean_g, const Face& face);

struct SixPositionSolution {
    Vec3 offset_mean_of_zero_g_faces{};  // the note's (PU + PD + Front + Back) / 4 per axis
    Vec3 offset_midpoint{};              // the note's midpoint of +1 g and -1 g
    Vec3 sensitivity{};                  // (+1 g reading - (-1 g reading)) / 2, in g per g
    Vec3 gain_error() const;             // sensitivity - 1
};

using SixFaceReadings = std::array<std::optional<Vec3>, 6>;

// Needs all six faces, indexed by face_index.
Result<SixPositionSolution> solve_six_position(const SixFaceReadings& readings);

// measured = matrix * true + offset: per-axis scale on the diagonal, cross-axis off it.
struct LinearSensorModel {
    std::array<Vec3, 3> matrix{};
    Vec3 offset{};
};

struct Orientation {
    Vec3 true_g{};
    Vec3 measured_g{};
};

struct LeastSquaresFit {
    LinearSensorModel model;
    double residual_rms_g = 0.0;
    double residual_max_g = 0.0;
    std::size_t orientations = 0;
};

// Twelve parameters from six or more orientations that span all three axes.
Result<LeastSquaresFit> fit_linear_model(const std::vector<Orientation>& orientations);

}  // namespace accelcal
