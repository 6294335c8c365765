#include <cmath>
#include <random>

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>

#include "accelcal/stats.hpp"
#include "accelcal/stillness.hpp"

using namespace accelcal;

namespace {

// A window of `n` samples around `mean`, white noise `sigma`, plus `sine` amplitude at
// `cycles` cycles per window starting at `phase`, quantised to `quantum`.
WindowStats window(std::mt19937& rng, const Vec3& mean, double sigma, std::size_t n, double quantum,
                   double sine = 0.0, double cycles = 0.0, double phase = 0.0) {
    std::normal_distribution<double> noise(0.0, sigma);
    SampleStats stats;
    for (std::size_t k = 0; k < n; ++k) {
        const double wobble =
            sine * std::sin(phase + 2 * 3.14159265 * cycles * static_cast<double>(k) / n);
        Vec3 s{};
        for (int i = 0; i < 3; ++i) {
            s[i] = std::round((mean[i] + wobble + noise(rng)) / quantum) * quantum;
        }
        stats.add(s);
    }
    return stats.window();
}

StillnessConfig config_for(double quantum) {
    StillnessConfig c;
    c.quantum_g = quantum;
    c.max_noise_g = 0.010;
    return c;
}

}  // namespace

TEST_CASE("sample statistics", "[stats]") {
    SampleStats stats;
    stats.add({1.0, 0.0, -1.0});
    stats.add({3.0, 0.0, -1.0});
    CHECK(stats.count() == 2);
    CHECK(stats.mean()[0] == Catch::Approx(2.0));
    CHECK(stats.stddev()[0] == Catch::Approx(std::sqrt(2.0)));
    CHECK(stats.stddev()[1] == 0.0);
}

TEST_CASE("samples needed for 0.2 mg at 3 sigma", "[stats]") {
    // sigma 1 mg: (3 x 1 / 0.2)^2 = 225 samples.
    CHECK(samples_for_noise(0.001, 0.0002, 3.0, 16, 100000) == 225);
    CHECK(samples_for_noise(0.0, 0.0002, 3.0, 16, 100000) == 16);
    CHECK(samples_for_noise(0.1, 0.0002, 3.0, 16, 5000) == 5000);
}

TEST_CASE("a still board is judged still after three agreeing windows", "[stillness]") {
    std::mt19937 rng(7);
    StillnessJudge judge(config_for(1.0 / 4096));
    const Vec3 flat{0.01, -0.02, 1.0};
    CHECK_FALSE(judge.add_window(window(rng, flat, 0.001, 64, 1.0 / 4096)).still);
    CHECK_FALSE(judge.add_window(window(rng, flat, 0.001, 64, 1.0 / 4096)).still);
    CHECK(judge.add_window(window(rng, flat, 0.001, 64, 1.0 / 4096)).still);
    REQUIRE(judge.noise_floor_g().has_value());
    CHECK(*judge.noise_floor_g() == Catch::Approx(0.001).epsilon(0.3));
}

TEST_CASE("a still board with noise below one count is still", "[stillness]") {
    std::mt19937 rng(8);
    StillnessJudge judge(config_for(1.0 / 256));
    const Vec3 flat{0.0, 0.0, 1.0};
    bool still = false;
    for (int k = 0; k < 3; ++k) {
        still = judge.add_window(window(rng, flat, 0.0005, 32, 1.0 / 256)).still;
    }
    CHECK(still);
}

TEST_CASE("a board being turned is not still", "[stillness]") {
    std::mt19937 rng(9);
    StillnessJudge judge(config_for(1.0 / 1024));
    // Tilting by about 2 degrees per window.
    for (int k = 0; k < 10; ++k) {
        const double a = 0.035 * k;
        auto verdict =
            judge.add_window(window(rng, {std::sin(a), 0.0, std::cos(a)}, 0.001, 64, 1.0 / 1024));
        CHECK_FALSE(verdict.still);
        if (k > 0) {
            CHECK(verdict.reason.find("moving") != std::string::npos);
        }
    }
}

TEST_CASE("a slow sway is caught though each window looks quiet", "[stillness]") {
    std::mt19937 rng(10);
    StillnessJudge judge(config_for(1.0 / 4096));
    // A 20 mg sinusoid with a period of 8 windows: within a window it barely moves.
    int still_verdicts = 0;
    for (int k = 0; k < 16; ++k) {
        const double phase = 2 * 3.14159265 * k / 8.0;
        if (judge
                .add_window(
                    window(rng, {0.0, 0.0, 1.0}, 0.001, 64, 1.0 / 4096, 0.02, 1.0 / 8, phase))
                .still) {
            ++still_verdicts;
        }
    }
    CHECK(still_verdicts == 0);
}

TEST_CASE("a vibrating board is refused by its noise", "[stillness]") {
    std::mt19937 rng(11);
    SECTION("a vibration over the limit") {
        StillnessJudge judge(config_for(1.0 / 1024));
        // 30 mg at 2 cycles per window: successive samples move together.
        for (int k = 0; k < 5; ++k) {
            auto verdict =
                judge.add_window(window(rng, {0.0, 0.0, 1.0}, 0.001, 64, 1.0 / 1024, 0.03, 2.0));
            CHECK_FALSE(verdict.still);
            CHECK(verdict.reason.find("vibrating") != std::string::npos);
        }
    }
    SECTION("white noise over the limit is a still, noisy part") {
        // The procedure fails it on its noise limit, as a measured defect.
        StillnessJudge judge(config_for(1.0 / 1024));
        StillnessVerdict verdict;
        for (int k = 0; k < 3; ++k) {
            verdict = judge.add_window(window(rng, {0.0, 0.0, 1.0}, 0.03, 64, 1.0 / 1024));
        }
        CHECK(verdict.still);
    }
    SECTION("noise grown well above the measured floor") {
        StillnessJudge judge(config_for(1.0 / 4096));
        for (int k = 0; k < 3; ++k) {
            (void)judge.add_window(window(rng, {0.0, 0.0, 1.0}, 0.0005, 64, 1.0 / 4096));
        }
        auto verdict =
            judge.add_window(window(rng, {0.0, 0.0, 1.0}, 0.0005, 64, 1.0 / 4096, 0.006, 10.0));
        CHECK_FALSE(verdict.still);
        CHECK(verdict.reason.find("floor") != std::string::npos);
    }
}

TEST_CASE("|g| alone is not motion: a still board with large offsets is still", "[stillness]") {
    std::mt19937 rng(12);
    // Offsets inside the register's reach: |g| 0.87 g and 1.20 g.
    const Vec3 pose = GENERATE(Vec3{0.05, -0.05, -0.135 + 1.0}, Vec3{0.2, 0.24, 0.16 + 1.0});
    StillnessJudge judge(config_for(1.0 / 4096));
    StillnessVerdict verdict;
    for (int k = 0; k < 3; ++k) {
        verdict = judge.add_window(window(rng, pose, 0.001, 64, 1.0 / 4096));
    }
    CHECK(verdict.still);
}

TEST_CASE("a shove is not still", "[stillness]") {
    std::mt19937 rng(13);
    StillnessJudge judge(config_for(1.0 / 1024));
    for (int k = 0; k < 2; ++k) {
        (void)judge.add_window(window(rng, {0.0, 0.0, 1.0}, 0.001, 64, 1.0 / 1024));
    }
    auto verdict = judge.add_window(window(rng, {0.0, 0.0, 0.6}, 0.001, 64, 1.0 / 1024));
    CHECK_FALSE(verdict.still);
    CHECK(verdict.reason.find("moving") != std::string::npos);
}

TEST_CASE("face detection from the gravity vector", "[face]") {
    CHECK(detect_face({0.0, 0.0, 1.0}) == Face{Axis::z, +1});
    CHECK(detect_face({0.0, 0.0, -1.0}) == Face{Axis::z, -1});
    CHECK(detect_face({0.99, 0.05, 0.1}) == Face{Axis::x, +1});
    CHECK(detect_face({0.02, -1.01, 0.0}) == Face{Axis::y, -1});
    // 45 degrees between two faces: neither.
    CHECK_FALSE(detect_face({0.7071, 0.0, 0.7071}).has_value());
    // 15 degrees is within the default 20 degree tolerance; 40 is beyond it and any offset
    // the register can hold (sin 40 = 643 mg against 342 + 250 mg).
    CHECK(detect_face({std::sin(0.2618), 0.0, std::cos(0.2618)}) == Face{Axis::z, +1});
    CHECK_FALSE(detect_face({std::sin(0.6981), 0.0, std::cos(0.6981)}).has_value());
    // Not a face: falling, or less gravity than any offset in reach explains.
    CHECK_FALSE(detect_face({0.0, 0.0, 0.5}).has_value());
    CHECK_FALSE(detect_face({0.02, 0.01, 0.05}).has_value());
    CHECK(tilt_from_face_deg({0.0, 0.0, 1.0}, Face{Axis::z, -1}) == Catch::Approx(180.0));
}

TEST_CASE("a level board is on its face with offsets out to the register's reach", "[face]") {
    // 250 mg on every axis, with or against gravity: 25 degrees off the face by angle.
    for (const Face& face : all_faces) {
        for (double up : {-0.25, 0.25}) {
            for (double side : {-0.25, 0.25}) {
                Vec3 reading{side, -side, side};
                reading[index(face.axis)] = face.sign * (1.0 + up);
                CHECK(detect_face(reading) == face);
            }
        }
    }
    // The same offsets and a 20 degree lean.
    CHECK(detect_face({0.25 + 0.34, 0.25, 0.94 - 0.24}) == Face{Axis::z, +1});
    CHECK(dominant_face({0.3, -0.1, -0.4}) == Face{Axis::z, -1});
    CHECK_FALSE(dominant_face({0.0, 0.0, 0.0}).has_value());
}

TEST_CASE("the face tolerance leaves no reading on two faces", "[face]") {
    const FaceDetectConfig config;
    const double tilt = config.max_tilt_deg * 3.14159265358979 / 180.0;
    CHECK(std::sin(tilt) + config.offset_reach_g < std::cos(tilt) - config.offset_reach_g);
    CHECK(config.offset_reach_g == Catch::Approx(0.25));
}

TEST_CASE("a still board is almost never refused as moving", "[stillness]") {
    // 40 000 windows of white noise, about the windows of 2500 faces: with each judged
    // against up to three kept ones on three axes, some 360 000 tests, with a count so
    // fine it adds no margin of its own. At 4 standard errors 43 are refused here; at the
    // default 5, 1.
    std::mt19937 rng(14);
    StillnessJudge judge(config_for(1e-7));
    int refused = 0;
    for (int k = 0; k < 40000; ++k) {
        const StillnessVerdict verdict =
            judge.add_window(window(rng, {0.0, 0.0, 1.0}, 0.002, 64, 1e-7));
        if (verdict.reason.starts_with("moving")) {
            ++refused;
        }
    }
    CHECK(refused <= 2);
}
