// Unit arithmetic for the MMA845xQ output data and the OFF_X/Y/Z offset registers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "accelcal/result.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

enum class Part { mma8451, mma8452, mma8453 };
enum class Range { g2 = 2, g4 = 4, g8 = 8 };

// Standard gravity; IIO reports acceleration scales in m/s^2 per count.
constexpr double standard_gravity = 9.80665;

// One OFF register LSB is exactly 1/512 g on every part and range.
constexpr double off_lsb_per_g = 512.0;
constexpr int off_register_min = -128;
constexpr int off_register_max = 127;

int data_bits(Part part);
int counts_per_g(Part part, Range range);

// OFF register LSBs per output count: the note's nine factors (1/8 ... x8).
double off_lsb_per_count(int counts_per_g);
double off_lsb_per_count(Part part, Range range);

// Counts per g from an IIO scale (m/s^2 per count). The parts' resolutions are powers of
// two; anything more than 1 % from one is not an MMA845x scale and is refused.
Result<int> counts_per_g_from_scale(double scale_m_s2);

// The scale that resolves best is the smallest one.
Result<double> finest_scale(const std::vector<double>& available);

double off_lsb_to_mg(double lsb);
double mg_from_g(double g);

// Two's complement views of register bytes and of left-justified output words.
int register_byte_to_lsb(std::uint8_t byte);
std::uint8_t lsb_to_register_byte(int lsb);
int output_word_to_counts(std::uint16_t left_justified_word, int bits);

// The register value that adds `correction_g` to an axis, rounded to nearest (ties away from
// zero). Refused with the axis and the value when the register cannot hold it.
Result<int> off_lsb_for_correction(Axis axis, double correction_g);

// The same for a whole vector: the first axis that does not fit is the error.
Result<Triple> off_lsb_for_corrections(const Vec3& correction_g);

std::string describe_off_range();

}  // namespace accelcal
