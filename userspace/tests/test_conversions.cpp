#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>

#include "accelcal/conversions.hpp"
#include "accelcal/solvers.hpp"

using namespace accelcal;
using Catch::Approx;

namespace {

// The register value AN4069's procedure would store for an output offset of `offset_counts`
// measured at `counts_per_g`: the correction is the negated offset, in OFF LSBs.
int register_for_offset_counts(double offset_counts, int counts_per_g) {
    const double offset_g = offset_counts / counts_per_g;
    auto lsb = off_lsb_for_correction(Axis::x, -offset_g);
    REQUIRE(lsb.ok());
    return *lsb;
}

}  // namespace

TEST_CASE("counts per g for every part and range", "[conversions]") {
    CHECK(counts_per_g(Part::mma8451, Range::g2) == 4096);
    CHECK(counts_per_g(Part::mma8451, Range::g4) == 2048);
    CHECK(counts_per_g(Part::mma8451, Range::g8) == 1024);
    CHECK(counts_per_g(Part::mma8452, Range::g2) == 1024);
    CHECK(counts_per_g(Part::mma8452, Range::g4) == 512);
    CHECK(counts_per_g(Part::mma8452, Range::g8) == 256);
    CHECK(counts_per_g(Part::mma8453, Range::g2) == 256);
    CHECK(counts_per_g(Part::mma8453, Range::g4) == 128);
    CHECK(counts_per_g(Part::mma8453, Range::g8) == 64);
}

TEST_CASE("the nine OFF-register factors of AN4069", "[conversions]") {
    // The note: 8451 divide by 8/4/2, 8452 divide by 2, x1, x2, 8453 x2/x4/x8.
    CHECK(off_lsb_per_count(Part::mma8451, Range::g2) == 1.0 / 8);
    CHECK(off_lsb_per_count(Part::mma8451, Range::g4) == 1.0 / 4);
    CHECK(off_lsb_per_count(Part::mma8451, Range::g8) == 1.0 / 2);
    CHECK(off_lsb_per_count(Part::mma8452, Range::g2) == 1.0 / 2);
    CHECK(off_lsb_per_count(Part::mma8452, Range::g4) == 1.0);
    CHECK(off_lsb_per_count(Part::mma8452, Range::g8) == 2.0);
    CHECK(off_lsb_per_count(Part::mma8453, Range::g2) == 2.0);
    CHECK(off_lsb_per_count(Part::mma8453, Range::g4) == 4.0);
    CHECK(off_lsb_per_count(Part::mma8453, Range::g8) == 8.0);
}

TEST_CASE("one OFF LSB is 1/512 g, not 2.000 mg", "[conversions]") {
    CHECK(off_lsb_to_mg(1) == Approx(1.953125));
    CHECK(off_lsb_to_mg(127) == Approx(248.046875));
    CHECK(off_lsb_to_mg(-128) == Approx(-250.0));
    // Using 2 mg per LSB would be off by 2.4 %, about 6 mg at the register's end.
    CHECK(127 * 2.0 - off_lsb_to_mg(127) == Approx(5.953125));
}

TEST_CASE("counts per g from IIO scales", "[conversions]") {
    // mainline mma8452 scales in m/s^2: 0.002394 (8451 2 g) ... 0.153229 (8453 8 g).
    CHECK(*counts_per_g_from_scale(0.002394) == 4096);
    CHECK(*counts_per_g_from_scale(0.009577) == 1024);
    CHECK(*counts_per_g_from_scale(0.038307) == 256);
    CHECK(*counts_per_g_from_scale(0.153229) == 64);
    CHECK(*counts_per_g_from_scale(standard_gravity / 512) == 512);
    CHECK_FALSE(counts_per_g_from_scale(0.003).ok());
    CHECK_FALSE(counts_per_g_from_scale(0.0).ok());
    CHECK_FALSE(counts_per_g_from_scale(-0.002394).ok());
    CHECK(*finest_scale({0.009577, 0.002394, 0.004788}) == Approx(0.002394));
    CHECK_FALSE(finest_scale({}).ok());
}

TEST_CASE("two's complement register edges", "[conversions]") {
    CHECK(register_byte_to_lsb(0x80) == -128);
    CHECK(register_byte_to_lsb(0x7F) == 127);
    CHECK(register_byte_to_lsb(0xFF) == -1);
    CHECK(register_byte_to_lsb(0x00) == 0);
    CHECK(lsb_to_register_byte(-128) == 0x80);
    CHECK(lsb_to_register_byte(127) == 0x7F);
    CHECK(lsb_to_register_byte(-2) == 0xFE);
    CHECK(lsb_to_register_byte(-4) == 0xFC);
    for (int lsb = -128; lsb <= 127; ++lsb) {
        CHECK(register_byte_to_lsb(lsb_to_register_byte(lsb)) == lsb);
    }
}

TEST_CASE("left-justified output words", "[conversions]") {
    // The note: 4095 is -1 as a 12-bit number, 16383 as 14-bit, 1023 as 10-bit.
    CHECK(output_word_to_counts(static_cast<std::uint16_t>(16383u << 2), 14) == -1);
    CHECK(output_word_to_counts(static_cast<std::uint16_t>(4095u << 4), 12) == -1);
    CHECK(output_word_to_counts(static_cast<std::uint16_t>(1023u << 6), 10) == -1);
    CHECK(output_word_to_counts(0x8000, 14) == -8192);
    CHECK(output_word_to_counts(0x7FFC, 14) == 8191);
    CHECK(output_word_to_counts(0x4000, 14) == 4096);
    CHECK(output_word_to_counts(0x0400, 10) == 16);
}

TEST_CASE("the register's range is -128..127 LSB, -250..+248 mg", "[conversions]") {
    CHECK(*off_lsb_for_correction(Axis::x, 127.0 / 512) == 127);
    CHECK(*off_lsb_for_correction(Axis::x, -128.0 / 512) == -128);
    // 127.49 rounds to 127 and fits; 127.5 rounds to 128 and does not.
    CHECK(*off_lsb_for_correction(Axis::y, 127.49 / 512) == 127);
    auto too_big = off_lsb_for_correction(Axis::y, 127.5 / 512);
    REQUIRE_FALSE(too_big.ok());
    CHECK(too_big.error().kind == ErrorKind::range);
    CHECK(too_big.error().message.find("axis Y") != std::string::npos);
    CHECK(too_big.error().message.find("+249.0 mg") != std::string::npos);
    auto too_small = off_lsb_for_correction(Axis::z, -0.260);
    REQUIRE_FALSE(too_small.ok());
    CHECK(too_small.error().message.find("axis Z needs an offset of -260.0 mg") !=
          std::string::npos);
    auto vector = off_lsb_for_corrections({0.0, 0.0, 0.3});
    REQUIRE_FALSE(vector.ok());
    CHECK(vector.error().message.find("axis Z") != std::string::npos);
}

TEST_CASE("the note's worked examples", "[conversions][an4069]") {
    // 14-bit 2 g, offset -12 counts: 12/8 = 1.5, the note stores +1 or +2.
    const int first = register_for_offset_counts(-12, 4096);
    CHECK((first == 1 || first == 2));
    CHECK(first == 2);  // rounded to nearest, ties away from zero
    // 14-bit 4 g, offset +9 counts: -2.25 -> -2, 0xFE.
    CHECK(register_for_offset_counts(9, 2048) == -2);
    CHECK(lsb_to_register_byte(register_for_offset_counts(9, 2048)) == 0xFE);
    // 14-bit 8 g, offset +5 counts: -2.5 -> the note allows -2 or -3.
    const int third = register_for_offset_counts(5, 1024);
    CHECK((third == -2 || third == -3));
    // 12-bit 8 g, offset +2 counts: -4, 0xFC.
    CHECK(register_for_offset_counts(2, 256) == -4);
    CHECK(lsb_to_register_byte(register_for_offset_counts(2, 256)) == 0xFC);
    // 10-bit 2 g, offset -5 counts: +10, 0x0A.
    CHECK(register_for_offset_counts(-5, 256) == 10);
    CHECK(lsb_to_register_byte(register_for_offset_counts(-5, 256)) == 0x0A);
}

TEST_CASE("where the note's sample listing goes wrong", "[conversions][an4069]") {
    SECTION("MMA8453Q Y axis: the listing divides by 2 where x2 belongs") {
        // Y offset -5 counts at 2 g: the listing computes 5/2 = 2 LSB, leaving 4 mg of the
        // 19.5 mg offset; the right value is 5 x 2 = 10, the same as the X axis gets.
        const int y = register_for_offset_counts(-5, 256);
        CHECK(y == 10);
        CHECK(y != 5 / 2);
        Vec3 offset{-5.0 / 256, -5.0 / 256, 0.0};
        auto registers = registers_nulling(offset, {0, 0, 0});
        REQUIRE(registers.ok());
        CHECK((*registers)[0] == (*registers)[1]);
    }
    SECTION("truncation instead of rounding") {
        // 14-bit 2 g, offset -15 counts (-3.66 mg): 15/8 = 1.875. The listing truncates to 1,
        // leaving -7 counts (-1.71 mg); rounding stores 2 and leaves +1 count (0.24 mg).
        CHECK(register_for_offset_counts(-15, 4096) == 2);
        const double left_truncated = -15 + 1 * 8;
        const double left_rounded = -15 + 2 * 8;
        CHECK(std::fabs(left_rounded) < std::fabs(left_truncated));
        // 12-bit 2 g, offset +3 counts: the listing's wrap-around gives -2 (floor of -1.5)
        // but offset -3 counts gives +1 (truncation toward zero): asymmetric by sign.
        CHECK(register_for_offset_counts(3, 1024) == -register_for_offset_counts(-3, 1024));
    }
    SECTION("sign handling on Z when the board is upside down") {
        // The listing always assumes Z reads +1 g. With -Z up on a 12-bit 2 g part and a
        // +10 count offset, Z reads -1014; the right correction is -10 counts = -5 LSB.
        const Vec3 mean{0.0, 0.0, (-1024.0 + 10.0) / 1024};
        const Vec3 offset = flat_offset(mean, Face{Axis::z, -1});
        auto registers = registers_nulling(offset, {0, 0, 0});
        REQUIRE(registers.ok());
        CHECK((*registers)[2] == -5);
    }
    SECTION("the current calibbias is taken into account, no need to clear first") {
        // Registers already hold +3 on X and the output still shows +4 counts at 8451 2 g:
        // the total is 3 - 4/8 = 2.5 -> 3 (ties away from zero) , not -1 or 0.
        auto registers = registers_nulling({4.0 / 4096, 0.0, 0.0}, {3, 0, 0});
        REQUIRE(registers.ok());
        CHECK((*registers)[0] == 3);
        auto more = registers_nulling({12.0 / 4096, 0.0, 0.0}, {3, 0, 0});
        REQUIRE(more.ok());
        CHECK((*more)[0] == 2);
    }
}

TEST_CASE("faces parse from their names", "[conversions]") {
    CHECK(parse_face("+X") == Face{Axis::x, +1});
    CHECK(parse_face("-z") == Face{Axis::z, -1});
    CHECK_FALSE(parse_face("X").has_value());
    CHECK_FALSE(parse_face("+W").has_value());
    CHECK(Face{Axis::y, -1}.name() == "-Y");
}
