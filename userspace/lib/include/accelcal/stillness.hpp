// Deciding from the data alone whether the board is still and which face is up.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>

#include "accelcal/stats.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

struct StillnessConfig {
    // One output count in g: a still board's window means may differ by a count of flicker.
    double quantum_g = 1.0 / 1024.0;
    // Window means must agree within this many standard errors.
    double agreement_sigmas = 4.0;
    // Consecutive agreeing windows needed.
    std::size_t windows = 3;
    // A window noisier than this many times the quietest window seen is motion, not noise.
    double noise_growth = 3.0;
    // Absolute ceiling on the per-sample noise (the limits' noise figure).
    double max_noise_g = 0.010;
    // |g| must be 1 g within this, or the board is accelerating.
    double gravity_tolerance_g = 0.1;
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
    double max_tilt_deg = 20.0;
    double gravity_tolerance_g = 0.15;
};

// The face whose axis is within max_tilt_deg of the gravity vector, if any.
std::optional<Face> detect_face(const Vec3& mean_g, const FaceDetectConfig& config = {});
double tilt_from_face_deg(const Vec3& mean_g, const Face& face);

}  // namespace accelcal
