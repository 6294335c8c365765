#include "accelcal/stillness.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace accelcal {

void StillnessJudge::reset() {
    recent_.clear();
}

StillnessVerdict StillnessJudge::judge_against(const WindowStats& older,
                                               const WindowStats& newer) const {
    for (Axis axis : all_axes) {
        const std::size_t i = index(axis);
        const double standard_error =
            std::sqrt(older.stddev[i] * older.stddev[i] / static_cast<double>(older.count) +
                      newer.stddev[i] * newer.stddev[i] / static_cast<double>(newer.count));
        const double allowed = config_.agreement_sigmas * standard_error + config_.quantum_g;
        const double moved = std::fabs(newer.mean[i] - older.mean[i]);
        if (moved > allowed) {
            return {false, fmt::format("moving: {} changed by {:.1f} mg, noise explains {:.1f} mg",
                                       axis_letter(axis), moved * 1e3, allowed * 1e3)};
        }
    }
    return {true, {}};
}

StillnessVerdict StillnessJudge::add_window(const WindowStats& window) {
    std::size_t noisiest = 0;
    for (std::size_t i = 1; i < 3; ++i) {
        if (window.stddev[i] > window.stddev[noisiest]) {
            noisiest = i;
        }
    }
    const double noise = window.stddev[noisiest];
    if (noise > config_.max_noise_g &&
        window.successive_ratio[noisiest] < config_.white_ratio_min) {
        recent_.clear();
        return {false, fmt::format("vibrating: noise {:.2f} mg over the limit {:.2f} mg, moving "
                                   "together from sample to sample",
                                   noise * 1e3, config_.max_noise_g * 1e3)};
    }
    if (!noise_floor_ || noise < *noise_floor_) {
        noise_floor_ = noise;
    }
    const double ceiling = config_.noise_growth * *noise_floor_ + config_.quantum_g;
    if (noise > ceiling) {
        recent_.clear();
        return {false, fmt::format("vibrating: noise {:.2f} mg, {:.1f}x the measured floor",
                                   noise * 1e3, noise / std::max(*noise_floor_, 1e-9))};
    }
    if (!recent_.empty()) {
        // Compare with every window kept, so slow drift cannot creep through in small steps.
        for (const WindowStats& older : recent_) {
            StillnessVerdict verdict = judge_against(older, window);
            if (!verdict.still) {
                recent_.clear();
                recent_.push_back(window);
                return verdict;
            }
        }
    }
    recent_.push_back(window);
    while (recent_.size() > config_.windows) {
        recent_.pop_front();
    }
    if (recent_.size() < config_.windows) {
        return {false,
                fmt::format("settling: {} of {} quiet windows", recent_.size(), config_.windows)};
    }
    return {true, {}};
}

double tilt_from_face_deg(const Vec3& mean_g, const Face& face) {
    const double magnitude = norm(mean_g);
    if (magnitude <= 0.0) {
        return 180.0;
    }
    const double cosine = std::clamp(face.sign * mean_g[index(face.axis)] / magnitude, -1.0, 1.0);
    return std::acos(cosine) * 180.0 / std::numbers::pi;
}

std::optional<Face> dominant_face(const Vec3& mean_g) {
    std::size_t up = 0;
    for (std::size_t i = 1; i < 3; ++i) {
        if (std::fabs(mean_g[i]) > std::fabs(mean_g[up])) {
            up = i;
        }
    }
    if (mean_g[up] == 0.0) {
        return std::nullopt;
    }
    return Face{static_cast<Axis>(up), mean_g[up] > 0 ? +1 : -1};
}

std::optional<Face> detect_face(const Vec3& mean_g, const FaceDetectConfig& config) {
    const double tilt = config.max_tilt_deg * std::numbers::pi / 180.0;
    const double min_vertical = std::cos(tilt) - config.offset_reach_g;
    const double max_horizontal = std::sin(tilt) + config.offset_reach_g;
    const std::optional<Face> face = dominant_face(mean_g);
    if (!face || face->sign * mean_g[index(face->axis)] < min_vertical) {
        return std::nullopt;
    }
    for (Axis axis : all_axes) {
        if (axis != face->axis && std::fabs(mean_g[index(axis)]) > max_horizontal) {
            return std::nullopt;
        }
    }
    return face;
}

}  // namespace accelcal
