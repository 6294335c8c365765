#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace accelcal {

enum class Axis { x = 0, y = 1, z = 2 };
constexpr std::array<Axis, 3> all_axes{Axis::x, Axis::y, Axis::z};

constexpr std::size_t index(Axis axis) {
    return static_cast<std::size_t>(axis);
}
constexpr char axis_letter(Axis axis) {
    return "XYZ"[index(axis)];
}

// Accelerations in units of g (standard gravity), one per axis.
using Vec3 = std::array<double, 3>;
using Triple = std::array<int, 3>;

inline double norm(const Vec3& v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

inline Vec3 operator-(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3 operator+(const Vec3& a, const Vec3& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3 operator*(double k, const Vec3& v) {
    return {k * v[0], k * v[1], k * v[2]};
}

// A face of the board: the axis that points up (reads +1 g) and its sign.
struct Face {
    Axis axis;
    int sign;  // +1 or -1

    bool operator==(const Face&) const = default;
    Vec3 gravity() const {
        Vec3 g{0.0, 0.0, 0.0};
        g[index(axis)] = sign;
        return g;
    }
    std::string name() const { return std::string(sign > 0 ? "+" : "-") + axis_letter(axis); }
};

constexpr std::array<Face, 6> all_faces{Face{Axis::x, +1}, Face{Axis::x, -1}, Face{Axis::y, +1},
                                        Face{Axis::y, -1}, Face{Axis::z, +1}, Face{Axis::z, -1}};

std::optional<Face> parse_face(std::string_view text);

}  // namespace accelcal
