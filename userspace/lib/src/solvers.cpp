#include "accelcal/solvers.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "accelcal/conversions.hpp"

namespace accelcal {

Vec3 remove_register_offset(const Vec3& measured_g, const Triple& off_lsb) {
    Vec3 out = measured_g;
    for (std::size_t i = 0; i < 3; ++i) {
        out[i] -= off_lsb[i] / off_lsb_per_g;
    }
    return out;
}

Vec3 correction_nulling(const Vec3& offset_g, const Triple& current_lsb) {
    Vec3 total{};
    for (std::size_t i = 0; i < 3; ++i) {
        total[i] = current_lsb[i] / off_lsb_per_g - offset_g[i];
    }
    return total;
}

Result<Triple> registers_nulling(const Vec3& offset_g, const Triple& current_lsb) {
    return off_lsb_for_corrections(correction_nulling(offset_g, current_lsb));
}

Vec3 flat_offset(const Vec3& mean_g, const Face& face) {
    return mean_g - face.gravity();
}

Vec3 SixPositionSolution::gain_error() const {
    return {sensitivity[0] - 1.0, sensitivity[1] - 1.0, sensitivity[2] - 1.0};
}

Result<SixPositionSolution> solve_six_position(const SixFaceReadings& readings) {
    for (const Face& face : all_faces) {
        if (!readings[face_index(face)]) {
            return make_error(ErrorKind::usage,
                              fmt::format("face {} has not been measured", face.name()));
        }
    }
    auto reading = [&](Axis up, int sign) -> const Vec3& {
        return *readings[face_index(Face{up, sign})];
    };
    SixPositionSolution solution;
    for (Axis axis : all_axes) {
        const std::size_t i = index(axis);
        double zero_g_sum = 0.0;
        for (Axis other : all_axes) {
            if (other == axis) {
                continue;
            }
            zero_g_sum += reading(other, +1)[i] + reading(other, -1)[i];
        }
        solution.offset_mean_of_zero_g_faces[i] = zero_g_sum / 4.0;
        const double up = reading(axis, +1)[i];
        const double down = reading(axis, -1)[i];
        solution.offset_midpoint[i] = (up + down) / 2.0;
        solution.sensitivity[i] = (up - down) / 2.0;
    }
    return solution;
}

Result<LeastSquaresFit> fit_linear_model(const std::vector<Orientation>& orientations) {
    if (orientations.size() < 6) {
        return make_error(ErrorKind::usage,
                          fmt::format("the 12-parameter fit needs at least 6 orientations, got {}",
                                      orientations.size()));
    }
    const Eigen::Index rows = static_cast<Eigen::Index>(orientations.size());
    Eigen::MatrixXd design(rows, 4);
    Eigen::MatrixXd measured(rows, 3);
    for (Eigen::Index r = 0; r < rows; ++r) {
        const Orientation& o = orientations[static_cast<std::size_t>(r)];
        design.row(r) << o.true_g[0], o.true_g[1], o.true_g[2], 1.0;
        measured.row(r) << o.measured_g[0], o.measured_g[1], o.measured_g[2];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
    if (qr.rank() < 4) {
        return make_error(
            ErrorKind::usage,
            "the orientations do not span all three axes: the fit is underdetermined");
    }
    // One solve covers the three axes: column k of `params` is axis k's row of the model.
    const Eigen::MatrixXd params = qr.solve(measured);
    LeastSquaresFit fit;
    fit.orientations = orientations.size();
    for (int axis = 0; axis < 3; ++axis) {
        for (int col = 0; col < 3; ++col) {
            fit.model.matrix[axis][col] = params(col, axis);
        }
        fit.model.offset[axis] = params(3, axis);
    }
    const Eigen::MatrixXd residual = measured - design * params;
    fit.residual_rms_g = std::sqrt(residual.squaredNorm() / static_cast<double>(residual.size()));
    fit.residual_max_g = residual.cwiseAbs().maxCoeff();
    return fit;
}

}  // namespace accelcal
