#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include "accelcal/flip.hpp"
#include "accelcal/solvers.hpp"

using namespace accelcal;

namespace {

// A part with a bias, gain and cross-axis errors, reading a gravity vector given in its
// own axes: bias + (1 + gain) g + cross g, the chip model's arithmetic.
struct Part {
    Vec3 bias_g{0.028, -0.019, 0.011};
    Vec3 gain{0.015, -0.012, 0.014};
    // cross[i][j]: the share of gravity along j that axis i reads
    std::array<Vec3, 3> cross{Vec3{0.0, 0.004, -0.005}, Vec3{0.003, 0.0, 0.005},
                              Vec3{-0.004, 0.002, 0.0}};

    Vec3 reads(const Vec3& gravity) const {
        Vec3 out = bias_g;
        for (std::size_t i = 0; i < 3; ++i) {
            out[i] += (1.0 + gain[i]) * gravity[i];
            for (std::size_t j = 0; j < 3; ++j) {
                out[i] += cross[i][j] * gravity[j];
            }
        }
        return out;
    }
    // What flat aims at: the reading lying exactly level with +Z up, less 1 g on Z.
    Vec3 level_target() const { return reads({0.0, 0.0, 1.0}) - Vec3{0.0, 0.0, 1.0}; }
};

constexpr Face plus_z{Axis::z, +1};

// Gravity in the board's axes on a table tilted `deg` about Y, turned 180 degrees about
// the vertical for pose 2 (its X and Y reversed against the table).
Vec3 tilted(double deg, bool turned) {
    const double a = deg * std::numbers::pi / 180.0;
    const double s = turned ? -1.0 : 1.0;
    return {s * std::sin(a), 0.0, std::cos(a)};
}

double max_abs_mg(const Vec3& v) {
    return 1e3 * std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
}

}  // namespace

TEST_CASE("flip: a tilted table cancels in the mean, the tilt is reported", "[flip]") {
    const Part part;
    const FlipPose pose1{plus_z, part.reads(tilted(0.3, false))};
    const FlipPose pose2{plus_z, part.reads(tilted(0.3, true))};
    auto solution = solve_flip(pose1, pose2);
    REQUIRE(solution.ok());
    // cos(0.3 deg) leaves 14 ug on Z; the horizontal axes are exact.
    CHECK(max_abs_mg(solution->part_offset_g - part.level_target()) < 0.02);
    CHECK(solution->tilt_axis_deg[0] == Catch::Approx(0.3 * (1.0 + part.gain[0])).epsilon(1e-3));
    CHECK(solution->tilt_deg == Catch::Approx(0.3).epsilon(0.02));
    CHECK(solution->tilt_g[2] == 0.0);
}

TEST_CASE("flip: one pose takes the tilt as offset, the mean does not", "[flip]") {
    const Part part;
    const Vec3 pose1 = part.reads(tilted(0.3, false));
    const Vec3 plain = flat_offset(pose1, plus_z);
    // 0.3 degrees is 5.2 mg on X: plain flat writes it into the register.
    CHECK(std::fabs(plain[0] - part.level_target()[0]) * 1e3 == Catch::Approx(5.3).margin(0.1));
    auto solution =
        solve_flip(FlipPose{plus_z, pose1}, FlipPose{plus_z, part.reads(tilted(0.3, true))});
    REQUIRE(solution.ok());
    CHECK(std::fabs(solution->part_offset_g[0] - part.level_target()[0]) * 1e3 < 0.001);
}

TEST_CASE("flip: gain and cross-axis errors stay in, as flat's target has them", "[flip]") {
    Part part;
    part.bias_g = {0.0, 0.0, 0.0};
    auto solution = solve_flip(FlipPose{plus_z, part.reads(tilted(0.2, false))},
                               FlipPose{plus_z, part.reads(tilted(0.2, true))});
    REQUIRE(solution.ok());
    // No offset at all, yet the cross-axis terms of Z's g and Z's gain error remain.
    CHECK(solution->part_offset_g[0] == Catch::Approx(part.cross[0][2]).margin(1e-6));
    CHECK(solution->part_offset_g[1] == Catch::Approx(part.cross[1][2]).margin(1e-6));
    CHECK(solution->part_offset_g[2] == Catch::Approx(part.gain[2]).margin(2e-5));
}

TEST_CASE("flip: the expected reading of a pose gives its own average back", "[flip]") {
    const Part part;
    const FlipPose pose1{plus_z, part.reads(tilted(0.5, false))};
    const FlipPose pose2{plus_z, part.reads(tilted(0.5, true))};
    auto solution = solve_flip(pose1, pose2);
    REQUIRE(solution.ok());
    // The check after the write predicts pose 2's reading with the tilt in it.
    const Vec3 expected = flip_expected_g(*solution, pose2);
    CHECK(max_abs_mg(expected + solution->part_offset_g - pose2.part_reading_g) < 1e-9);
    CHECK(std::fabs(expected[0] + std::sin(0.5 * std::numbers::pi / 180.0)) < 2e-4);
}

TEST_CASE("flip: a board that turned face between the poses is refused", "[flip]") {
    const Part part;
    auto solution = solve_flip(FlipPose{plus_z, part.reads({0.0, 0.0, 1.0})},
                               FlipPose{Face{Axis::z, -1}, part.reads({0.0, 0.0, -1.0})});
    REQUIRE_FALSE(solution.ok());
    CHECK(solution.error().kind == ErrorKind::procedure);
    CHECK(solution.error().message.find("+Z up and pose 2 has -Z") != std::string::npos);
}

TEST_CASE("flip: pose 2 without pose 1 is refused", "[flip]") {
    auto solution = solve_flip(std::nullopt, FlipPose{plus_z, {0.0, 0.0, 1.0}});
    REQUIRE_FALSE(solution.ok());
    CHECK(solution.error().kind == ErrorKind::usage);
    CHECK(solution.error().message.find("--pose 1") != std::string::npos);
}
