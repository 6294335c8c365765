#include <random>

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include "accelcal/conversions.hpp"
#include "accelcal/limits.hpp"
#include "accelcal/solvers.hpp"

using namespace accelcal;
using Catch::Approx;

namespace {

// A synthetic sensor: measured = matrix * true + offset.
Vec3 sensor_output(const LinearSensorModel& model, const Vec3& true_g) {
    Vec3 out = model.offset;
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
            out[row] += model.matrix[row][col] * true_g[col];
        }
    }
    return out;
}

LinearSensorModel example_model() {
    LinearSensorModel m;
    m.matrix = {Vec3{1.021, 0.004, -0.007}, Vec3{-0.003, 0.985, 0.009}, Vec3{0.006, -0.002, 1.012}};
    m.offset = {0.0171, -0.0093, 0.0426};
    return m;
}

SixFaceReadings six_readings(const LinearSensorModel& model) {
    SixFaceReadings readings;
    for (const Face& face : all_faces) {
        readings[face_index(face)] = sensor_output(model, face.gravity());
    }
    return readings;
}

}  // namespace

TEST_CASE("flat method: Cal = -a on X and Y, S - a on Z", "[solvers]") {
    // 12-bit 2 g board flat: X +7, Y -3, Z 1040 counts.
    const Vec3 mean{7.0 / 1024, -3.0 / 1024, 1040.0 / 1024};
    const Vec3 offset = flat_offset(mean, Face{Axis::z, +1});
    CHECK(offset[0] * 1024 == Approx(7.0));
    CHECK(offset[1] * 1024 == Approx(-3.0));
    CHECK(offset[2] * 1024 == Approx(16.0));
    auto registers = registers_nulling(offset, {0, 0, 0});
    REQUIRE(registers.ok());
    // One OFF LSB is 2 counts at 12-bit 2 g: -3.5 -> -4, +1.5 -> +2, -8.
    CHECK(*registers == Triple{-4, 2, -8});
}

TEST_CASE("flat method on another face", "[solvers]") {
    const Vec3 mean{-1.0 + 0.01, 0.002, -0.004};
    const Vec3 offset = flat_offset(mean, Face{Axis::x, -1});
    CHECK(offset[0] == Approx(0.01));
    CHECK(offset[1] == Approx(0.002));
    CHECK(offset[2] == Approx(-0.004));
}

TEST_CASE("registers are taken out of a reading", "[solvers]") {
    const Vec3 part = remove_register_offset({0.01, 0.0, 1.0}, {5, -3, 0});
    CHECK(part[0] == Approx(0.01 - 5.0 / 512));
    CHECK(part[1] == Approx(3.0 / 512));
    CHECK(part[2] == Approx(1.0));
}

TEST_CASE("the register's reach as a check, on the rounding's edges", "[solvers][range]") {
    // Registers at +10 LSB and an offset of +300 mg on Y: the total must be -143.6 LSB.
    const Vec3 correction = correction_nulling({0.0, 0.3, 0.0}, {0, 10, 0});
    CHECK(correction[1] * off_lsb_per_g == Catch::Approx(-143.6));
    CHECK(correction[0] == 0.0);
    const LimitCheck beyond = register_reach_check(correction);
    CHECK(beyond.name == "register_reach_mg");
    CHECK_FALSE(beyond.pass);
    CHECK(beyond.value == Catch::Approx(280.47).margin(0.01));
    CHECK(beyond.limit == Catch::Approx(250.98).margin(0.01));
    // +127.4 LSB rounds to 127 and fits; +127.5 rounds to 128 and does not.
    CHECK(register_reach_check({0.0, 0.0, 127.4 / off_lsb_per_g}).pass);
    const LimitCheck edge = register_reach_check({0.0, 0.0, 127.5 / off_lsb_per_g});
    CHECK_FALSE(edge.pass);
    CHECK(edge.limit == Catch::Approx(249.02).margin(0.01));
    // The worst axis is the one furthest past its own end.
    CHECK(register_reach_check({-0.2495, 0.2485, 0.0}).limit == Catch::Approx(249.02).margin(0.01));
}

TEST_CASE("six-position: mean of the four 0 g faces and the midpoint", "[solvers]") {
    // Figure 3 of the note, for a part with offsets and gain errors but no cross-axis.
    LinearSensorModel model;
    model.matrix = {Vec3{1.02, 0.0, 0.0}, Vec3{0.0, 0.97, 0.0}, Vec3{0.0, 0.0, 1.005}};
    model.offset = {0.012, -0.020, 0.031};
    auto solution = solve_six_position(six_readings(model));
    REQUIRE(solution.ok());
    for (int i = 0; i < 3; ++i) {
        CHECK(solution->offset_mean_of_zero_g_faces[i] == Approx(model.offset[i]));
        CHECK(solution->offset_midpoint[i] == Approx(model.offset[i]));
        CHECK(solution->sensitivity[i] == Approx(model.matrix[i][i]));
    }
    CHECK(solution->gain_error()[1] == Approx(-0.03));
}

TEST_CASE("six-position formulas follow the note's face table", "[solvers]") {
    // Hand-built readings: X is read as 0 g on PU (-Y up), PD (+Y), Front (+Z), Back (-Z).
    SixFaceReadings r;
    r[face_index({Axis::y, -1})] = Vec3{0.010, -1.0, 0.0};  // portrait up
    r[face_index({Axis::y, +1})] = Vec3{0.014, 1.0, 0.0};   // portrait down
    r[face_index({Axis::z, +1})] = Vec3{0.008, 0.0, 1.0};   // front
    r[face_index({Axis::z, -1})] = Vec3{0.012, 0.0, -1.0};  // back
    r[face_index({Axis::x, -1})] = Vec3{-0.99, 0.0, 0.0};   // landscape left
    r[face_index({Axis::x, +1})] = Vec3{1.03, 0.0, 0.0};    // landscape right
    auto solution = solve_six_position(r);
    REQUIRE(solution.ok());
    CHECK(solution->offset_mean_of_zero_g_faces[0] == Approx(0.011));
    CHECK(solution->offset_midpoint[0] == Approx(0.02));
    CHECK(solution->sensitivity[0] == Approx(1.01));
}

TEST_CASE("six-position needs all six faces", "[solvers]") {
    SixFaceReadings readings = six_readings(example_model());
    readings[face_index({Axis::y, +1})].reset();
    auto solution = solve_six_position(readings);
    REQUIRE_FALSE(solution.ok());
    CHECK(solution.error().message.find("+Y") != std::string::npos);
}

TEST_CASE("least-squares fit recovers a known 12-parameter model", "[solvers][lsq]") {
    const LinearSensorModel truth = example_model();
    std::mt19937 rng(1234);
    std::normal_distribution<double> noise(0.0, 0.0002);
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
    std::vector<Orientation> orientations;
    for (const Face& face : all_faces) {
        orientations.push_back({face.gravity(), sensor_output(truth, face.gravity())});
    }
    for (int k = 0; k < 20; ++k) {
        const double a = angle(rng), b = angle(rng) / 2;
        const Vec3 g{std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b)};
        Vec3 m = sensor_output(truth, g);
        for (double& v : m) {
            v += noise(rng);
        }
        orientations.push_back({g, m});
    }
    auto fit = fit_linear_model(orientations);
    REQUIRE(fit.ok());
    for (int row = 0; row < 3; ++row) {
        CHECK(fit->model.offset[row] == Approx(truth.offset[row]).margin(2e-4));
        for (int col = 0; col < 3; ++col) {
            CHECK(fit->model.matrix[row][col] == Approx(truth.matrix[row][col]).margin(3e-4));
        }
    }
    CHECK(fit->residual_rms_g < 0.0004);
    CHECK(fit->residual_rms_g > 0.00005);  // the noise shows up in the residual
    CHECK(fit->orientations == 26);
}

TEST_CASE("least-squares fit is exact on the six faces of a noiseless part", "[solvers][lsq]") {
    const LinearSensorModel truth = example_model();
    std::vector<Orientation> orientations;
    for (const Face& face : all_faces) {
        orientations.push_back({face.gravity(), sensor_output(truth, face.gravity())});
    }
    auto fit = fit_linear_model(orientations);
    REQUIRE(fit.ok());
    CHECK(fit->model.offset[2] == Approx(truth.offset[2]).margin(1e-12));
    CHECK(fit->model.matrix[0][1] == Approx(truth.matrix[0][1]).margin(1e-12));
    CHECK(fit->residual_max_g < 1e-12);
}

TEST_CASE("least-squares fit refuses too few or degenerate orientations", "[solvers][lsq]") {
    std::vector<Orientation> five(5, Orientation{{0, 0, 1}, {0, 0, 1}});
    CHECK_FALSE(fit_linear_model(five).ok());
    // Six orientations that never tilt X: X's column is unknown.
    std::vector<Orientation> flat_only;
    for (int k = 0; k < 6; ++k) {
        flat_only.push_back({{0.0, k % 2 ? 1.0 : -1.0, k < 3 ? 0.0 : 1.0}, {0, 0, 1}});
    }
    auto fit = fit_linear_model(flat_only);
    REQUIRE_FALSE(fit.ok());
    CHECK(fit.error().message.find("span") != std::string::npos);
}
