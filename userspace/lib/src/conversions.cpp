#include "accelcal/conversions.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace accelcal {

int data_bits(Part part) {
    switch (part) {
        case Part::mma8451:
            return 14;
        case Part::mma8452:
            return 12;
        case Part::mma8453:
            return 10;
    }
    return 0;
}

int counts_per_g(Part part, Range range) {
    // A signed n-bit output spans -range..+range g.
    const int full_scale_counts = 1 << (data_bits(part) - 1);
    return full_scale_counts / static_cast<int>(range);
}

double off_lsb_per_count(int counts_per_g) {
    return off_lsb_per_g / counts_per_g;
}

double off_lsb_per_count(Part part, Range range) {
    return off_lsb_per_count(counts_per_g(part, range));
}

Result<int> counts_per_g_from_scale(double scale_m_s2) {
    if (!(scale_m_s2 > 0.0) || !std::isfinite(scale_m_s2)) {
        return make_error(ErrorKind::device, fmt::format("invalid scale {}", scale_m_s2));
    }
    const double counts = standard_gravity / scale_m_s2;
    const double power = std::exp2(std::round(std::log2(counts)));
    if (std::fabs(counts - power) > 0.01 * power) {
        return make_error(ErrorKind::device,
                          fmt::format("scale {} m/s^2 is {:.2f} counts/g, not a power of two "
                                      "as every MMA845x resolution is",
                                      scale_m_s2, counts));
    }
    return static_cast<int>(power);
}

Result<double> finest_scale(const std::vector<double>& available) {
    if (available.empty()) {
        return make_error(ErrorKind::device, "the device lists no available scales");
    }
    return *std::min_element(available.begin(), available.end());
}

double off_lsb_to_mg(double lsb) {
    return lsb * 1000.0 / off_lsb_per_g;
}
double mg_from_g(double g) {
    return g * 1000.0;
}

int register_byte_to_lsb(std::uint8_t byte) {
    return byte < 0x80 ? byte : byte - 256;
}

std::uint8_t lsb_to_register_byte(int lsb) {
    return static_cast<std::uint8_t>(lsb & 0xff);
}

int output_word_to_counts(std::uint16_t left_justified_word, int bits) {
    const int shift = 16 - bits;
    const int value = left_justified_word >> shift;
    const int sign_bit = 1 << (bits - 1);
    return (value & sign_bit) ? value - (1 << bits) : value;
}

std::string describe_off_range() {
    return fmt::format("{:+.1f}..{:+.1f} mg ({}..{} LSB)", off_lsb_to_mg(off_register_min),
                       off_lsb_to_mg(off_register_max), off_register_min, off_register_max);
}

Result<int> off_lsb_for_correction(Axis axis, double correction_g) {
    const double exact = correction_g * off_lsb_per_g;
    if (!std::isfinite(exact)) {
        return make_error(ErrorKind::range,
                          fmt::format("axis {}: correction is not a number", axis_letter(axis)));
    }
    const long rounded = std::lround(exact);
    if (rounded < off_register_min || rounded > off_register_max) {
        return make_error(
            ErrorKind::range,
            fmt::format("axis {} needs an offset of {:+.1f} mg ({:+.1f} LSB), beyond "
                        "the register's {}",
                        axis_letter(axis), mg_from_g(correction_g), exact, describe_off_range()));
    }
    return static_cast<int>(rounded);
}

Result<Triple> off_lsb_for_corrections(const Vec3& correction_g) {
    Triple lsb{};
    for (Axis axis : all_axes) {
        auto one = off_lsb_for_correction(axis, correction_g[index(axis)]);
        if (!one) {
            return one.error();
        }
        lsb[index(axis)] = *one;
    }
    return lsb;
}

std::optional<Face> parse_face(std::string_view text) {
    if (text.size() != 2 || (text[0] != '+' && text[0] != '-')) {
        return std::nullopt;
    }
    const int sign = text[0] == '+' ? +1 : -1;
    switch (text[1]) {
        case 'x':
        case 'X':
            return Face{Axis::x, sign};
        case 'y':
        case 'Y':
            return Face{Axis::y, sign};
        case 'z':
        case 'Z':
            return Face{Axis::z, sign};
        default:
            return std::nullopt;
    }
}

}  // namespace accelcal
