#include "accelcal/limits.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "accelcal/conversions.hpp"

namespace accelcal {

Result<Limits> parse_limits(std::string_view json_text) {
    const nlohmann::json doc = nlohmann::json::parse(json_text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        return make_error(ErrorKind::usage, "limits: not a JSON object");
    }
    Limits limits;
    for (const auto& [key, value] : doc.items()) {
        double* target = nullptr;
        if (key == "offset_mg") {
            target = &limits.max_offset_mg;
        } else if (key == "sensitivity_error_pct") {
            target = &limits.max_sensitivity_error_pct;
        } else if (key == "noise_mg") {
            target = &limits.max_noise_mg;
        } else if (key == "residual_mg") {
            target = &limits.max_residual_mg;
        } else if (key == "horizontal_offset_mg") {
            target = &limits.max_horizontal_offset_mg;
        } else if (key == "tilt_deg") {
            target = &limits.max_tilt_deg;
        } else {
            return make_error(ErrorKind::usage, fmt::format("limits: unknown key \"{}\"", key));
        }
        if (!value.is_number() || !(value.get<double>() > 0.0)) {
            return make_error(ErrorKind::usage,
                              fmt::format("limits: \"{}\" must be a positive number", key));
        }
        *target = value.get<double>();
    }
    return limits;
}

namespace {

double max_abs(const Vec3& v) {
    return std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
}

LimitCheck make_check(std::string name, double value, double limit) {
    return LimitCheck{std::move(name), value, limit, value <= limit};
}

}  // namespace

std::vector<LimitCheck> check_limits(const Measurements& measured, const Limits& limits) {
    std::vector<LimitCheck> checks;
    checks.push_back(
        make_check("offset_mg", max_abs(measured.offset_g) * 1e3, limits.max_offset_mg));
    checks.push_back(make_check("noise_mg", max_abs(measured.noise_g) * 1e3, limits.max_noise_mg));
    if (measured.residual_g) {
        checks.push_back(
            make_check("residual_mg", max_abs(*measured.residual_g) * 1e3, limits.max_residual_mg));
    }
    if (measured.horizontal_offset_g) {
        checks.push_back(make_check("horizontal_offset_mg", *measured.horizontal_offset_g * 1e3,
                                    limits.max_horizontal_offset_mg));
    }
    if (measured.tilt_deg) {
        checks.push_back(make_check("tilt_deg", *measured.tilt_deg, limits.max_tilt_deg));
    }
    if (measured.sensitivity) {
        const Vec3& s = *measured.sensitivity;
        const Vec3 error{s[0] - 1.0, s[1] - 1.0, s[2] - 1.0};
        checks.push_back(make_check("sensitivity_error_pct", max_abs(error) * 100.0,
                                    limits.max_sensitivity_error_pct));
    }
    return checks;
}

LimitCheck register_reach_check(const Vec3& correction_g) {
    LimitCheck worst{"register_reach_mg", 0.0, 0.0, true};
    double worst_share = -1.0;
    for (Axis axis : all_axes) {
        const double correction = correction_g[index(axis)];
        const double end_lsb = correction < 0 ? -off_register_min : off_register_max;
        const double edge_mg = off_lsb_to_mg(end_lsb + 0.5);
        const double share = std::fabs(correction) * 1e3 / edge_mg;
        if (share > worst_share) {
            worst_share = share;
            worst = LimitCheck{"register_reach_mg", std::fabs(correction) * 1e3, edge_mg,
                               off_lsb_for_correction(axis, correction).ok()};
        }
    }
    return worst;
}

bool all_pass(const std::vector<LimitCheck>& checks) {
    return std::all_of(checks.begin(), checks.end(), [](const LimitCheck& c) { return c.pass; });
}

}  // namespace accelcal
