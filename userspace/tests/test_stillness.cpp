#include <cmath>
#include <random>

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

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
    SECTION("noise above the ceiling") {
        StillnessJudge judge(config_for(1.0 / 1024));
        for (int k = 0; k < 5; ++k) {
            auto verdict = judge.add_window(window(rng, {0.0, 0.0, 1.0}, 0.03, 64, 1.0 / 1024));
            CHECK_FALSE(verdict.still);
            CHECK(verdict.reason.find("vibrating") != std::string::npos);
        }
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

TEST_CASE("free fall or a shove is not still", "[stillness]") {
    std::mt19937 rng(12);
    StillnessJudge judge(config_for(1.0 / 1024));
    auto verdict = judge.add_window(window(rng, {0.0, 0.0, 0.6}, 0.001, 64, 1.0 / 1024));
    CHECK_FALSE(verdict.still);
    CHECK(verdict.reason.find("accelerating") != std::string::npos);
}

TEST_CASE("face detection from the gravity vector", "[face]") {
    CHECK(detect_face({0.0, 0.0, 1.0}) == Face{Axis::z, +1});
    CHECK(detect_face({0.0, 0.0, -1.0}) == Face{Axis::z, -1});
    CHECK(detect_face({0.99, 0.05, 0.1}) == Face{Axis::x, +1});
    CHECK(detect_face({0.02, -1.01, 0.0}) == Face{Axis::y, -1});
    // 45 degrees between two faces: neither.
    CHECK_FALSE(detect_face({0.7071, 0.0, 0.7071}).has_value());
    // 15 degrees is within the default 20 degree tolerance, 25 is not.
    CHECK(detect_face({std::sin(0.2618), 0.0, std::cos(0.2618)}) == Face{Axis::z, +1});
    CHECK_FALSE(detect_face({std::sin(0.4363), 0.0, std::cos(0.4363)}).has_value());
    // Not 1 g: falling or shaken.
    CHECK_FALSE(detect_face({0.0, 0.0, 0.5}).has_value());
    CHECK(tilt_from_face_deg({0.0, 0.0, 1.0}, Face{Axis::z, -1}) == Catch::Approx(180.0));
}
