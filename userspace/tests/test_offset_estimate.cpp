#include <cmath>
#include <random>

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include "accelcal/conversions.hpp"
#include "accelcal/offset_estimate.hpp"
#include "accelcal/stats.hpp"

using namespace accelcal;
using Catch::Approx;

TEST_CASE("merging two runs of samples equals adding them one by one") {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.002);
    SampleStats all, first, second;
    for (int k = 0; k < 300; ++k) {
        const Vec3 s{0.01 + noise(rng), -0.02 + noise(rng),
                     1.0 + noise(rng) + (k < 100 ? 0.001 : 0)};
        all.add(s);
        (k < 100 ? first : second).add(s);
    }
    first.merge(second);
    REQUIRE(first.count() == all.count());
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(first.mean()[i] == Approx(all.mean()[i]).epsilon(1e-12));
        CHECK(first.stddev()[i] == Approx(all.stddev()[i]).epsilon(1e-9));
    }
    SampleStats empty;
    empty.merge(all);
    CHECK(empty.mean()[2] == Approx(all.mean()[2]));
    all.merge(SampleStats{});
    CHECK(all.count() == 300);
}

TEST_CASE("an offset estimate predicts the residual of any register values") {
    // 10 mg measured with +3 LSB already applied: the part itself is off by 10 - 3/512 g.
    const OffsetEstimate estimate({0.010, -0.004, 0.0}, {3, 0, -2}, 900);
    const Vec3 part = estimate.part_offset_g();
    CHECK(part[0] == Approx(0.010 - 3 / 512.0));
    CHECK(part[2] == Approx(2 / 512.0));
    const Vec3 residual = estimate.residual_with({-2, 2, -2});
    CHECK(residual[0] == Approx(0.010 - 5 / 512.0));
    CHECK(residual[1] == Approx(-0.004 + 2 / 512.0));
    CHECK(residual[2] == Approx(0.0).margin(1e-15));
}

TEST_CASE("a re-measurement that fits the estimate is absorbed by sample count") {
    OffsetEstimate estimate({0.0010, 0.0, 0.0}, {0, 0, 0}, 750);
    const Triple written{-1, 0, 0};
    const double noise = 0.002;
    // After the write the part should read 1 mg - 1.953 mg; it reads 0.1 mg more.
    const Vec3 measured{0.0010 - 1 / 512.0 + 0.0001, 0.0, 0.0};
    const Agreement fit = estimate.agreement(measured, written, 150, noise, 1 / 4096.0);
    CHECK(fit.agrees);
    CHECK(fit.difference_g[0] == Approx(0.0001));
    CHECK(fit.tolerance_g == Approx(4 * noise * std::sqrt(1 / 750.0 + 1 / 150.0)));
    estimate.absorb(measured, written, 150);
    CHECK(estimate.samples() == 900);
    CHECK(estimate.residual_with(written)[0] == Approx(0.0010 - 1 / 512.0 + 0.0001 * 150 / 900));
}

TEST_CASE("a re-measurement off by more than noise explains does not fit") {
    const OffsetEstimate estimate({0.0, 0.0, 0.0}, {0, 0, 0}, 750);
    // A register that moved the output by half what it should, or a board that was bumped.
    const Vec3 measured{0.0, -0.5 / 512.0, 0.0};
    const Agreement fit = estimate.agreement(measured, {0, -1, 0}, 150, 0.002, 1 / 4096.0);
    CHECK_FALSE(fit.agrees);
    CHECK(fit.difference_g[1] == Approx(0.5 / 512.0));
    CHECK(fit.tolerance_g < 0.5 / 512.0);
}

TEST_CASE("below half a count of noise, a count of disagreement is allowed") {
    const OffsetEstimate estimate({0.0, 0.0, 0.0}, {0, 0, 0}, 900);
    const double count = 1 / 256.0;  // a 10-bit part at 2 g
    const Vec3 one_count_off{count, 0.0, 0.0};
    CHECK(estimate.agreement(one_count_off, {0, 0, 0}, 150, 0.0005, count).agrees);
    CHECK_FALSE(estimate.agreement(one_count_off, {0, 0, 0}, 150, 0.0030, count).agrees);
    CHECK_FALSE(estimate.agreement({2.5 * count, 0, 0}, {0, 0, 0}, 150, 0.0005, count).agrees);
}
