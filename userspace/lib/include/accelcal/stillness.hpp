// Deciding from the data alone whether the board is still and which face is up.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>

#include "accelcal/conversions.hpp"
#include "accelcal/stats.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

struct StillnessConfig {
    // One output count in g: a still board's window means may differ by a count of flicker.
    double quantum_g = 1.0 / 1024.0;
    // Window means must agree within this many standard errors. Each window is judged
    // against up to three kept ones on three axes, about 130 tests for a face, and the
    // standard errors are estimated from a window's samples (64 at the 800 Hz the helper
    // picks, as few as 8 at a low --odr), which fattens the tail: 4 refused
    // one still board as moving in the bench's full run (1.6 mg against 1.6 mg allowed),
    // and 43 of 40 000 windows of white noise with no count of margin (test_stillness),
    // where 5 refuses 1. A turn or a push moves the mean far more than the 2 mg that 5
    // allows a window of the 14-bit part.
    double agreement_sigmas = 5.0;
    // Consecutive agreeing windows needed.
    std::size_t windows = 3;
    // A window noisier than this many times the quietest window seen is motion, not noise.
    double noise_growth = 3.0;
    // The limits' noise figure. Noise over it is motion only when it is not white: a part
    // this noisy is still, and fails its noise limit as a measured defect.
    double max_noise_g = 0.010;
    // Under this von Neumann ratio (2 for white noise) successive samples move together:
    // a vibration. Four standard errors of the ratio below 2 at 64 samples.
    double white_ratio_min = 1.0;
    // No |g| test: a still board's offsets, its as-found registers included, may reach
    // 2 x 250 mg per axis, |g| 0.13 to 1.87 g, which no bound can tell from free fall, and a
    // still board past the register's reach is to be refused with its axis, not waited for.
    // A shove shows as noise over the floor, a push or a turn as window means that differ.
};

struct StillnessVerdict {
    bool still = false;
    std::string reason;  // what it is waiting for, when not still
};

class StillnessJudge {
  public:
    explicit StillnessJudge(StillnessConfig config) : config_(config) {}

    StillnessVerdict add_window(const WindowStats& window);
    void reset();
    // The quietest per-axis noise seen so far: the measured noise floor.
    std::optional<double> noise_floor_g() const { return noise_floor_; }

  private:
    StillnessVerdict judge_against(const WindowStats& older, const WindowStats& newer) const;

    StillnessConfig config_;
    std::deque<WindowStats> recent_;
    std::optional<double> noise_floor_;
};

struct FaceDetectConfig {
    // How far the board may lean off the face, on top of its offsets.
    double max_tilt_deg = 20.0;
    // The offset any axis may carry: the register's reach, 128/512 g. A level board with
    // that offset on every axis reads its face 25 degrees off, so no angle test can allow
    // the offsets; the test is per axis, as the offsets are.
    double offset_reach_g = -off_register_min / off_lsb_per_g;
};

// The face up when the vertical axis reads at least cos(tilt) - reach and each other axis
// at most sin(tilt) + reach: 0.69 g and 0.59 g by default, which no reading meets for two
// faces at once. None between faces, in free fall, or past the reach and the tilt.
std::optional<Face> detect_face(const Vec3& mean_g, const FaceDetectConfig& config = {});
// The face whose axis reads the most gravity, however far off; none for a zero reading.
std::optional<Face> dominant_face(const Vec3& mean_g);
double tilt_from_face_deg(const Vec3& mean_g, const Face& face);

}  // namespace accelcal
