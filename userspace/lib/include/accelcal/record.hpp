// What one run measured and did, for the tty table, --json and --log.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "accelcal/flip.hpp"
#include "accelcal/limits.hpp"
#include "accelcal/solvers.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

struct DeviceInfo {
    std::string id;
    std::string name;
    std::string label;
    std::string bus_address;  // e.g. "i2c-3/0x1c"; empty when unknown
    std::string store_key;
};

struct FaceAverage {
    std::string face;
    Vec3 mean_g{};   // raw average as read, registers applied
    Vec3 noise_g{};  // per-sample standard deviation
    std::size_t samples = 0;
};

struct CalibrationRecord {
    std::string procedure;
    std::string tool_version;
    std::string timestamp;
    std::string serial;
    DeviceInfo device;
    int counts_per_g = 0;
    Triple as_found_lsb{};
    std::optional<Triple> as_left_lsb;
    Vec3 as_found_offset_g{};  // 0 g offset with the as-found registers applied
    Vec3 part_offset_g{};      // the same with the registers taken out
    std::optional<Vec3> residual_g;
    Vec3 noise_g{};
    std::size_t samples_per_face = 0;
    double device_time_s = 0.0;  // samples taken / ODR, this run
    // The part of it spent waiting for the board to lie still in an accepted pose.
    double waiting_time_s = 0.0;
    std::optional<SixPositionSolution> six;
    std::optional<LeastSquaresFit> lsq;
    // flat and flat --flip: the face up; its other two axes' part_offset_g is what flat
    // took as offset there, the table's tilt included unless flip cancelled it.
    std::optional<Face> flat_face;
    // flat --flip: the tilt the two poses found.
    std::optional<FlipSolution> flip;
    std::vector<FaceAverage> faces;
    std::vector<LimitCheck> checks;
    std::vector<std::string> notes;
    bool pass = false;
    // Why a measured board failed, for the operator and the line; empty on a pass.
    std::string failure;
};

// The shape of every JSON document the tool prints or logs; a reader checks it before it
// trusts a key. 1 (unnumbered) had the device as a bare store key in register and error
// records and no command; 2 gives every document the keys of RecordHeader.
inline constexpr int record_schema_version = 2;

// What every document starts with, whatever its kind, so that one parser finds the board,
// the run and the tool in a calibration, a register write and an error alike.
struct RecordHeader {
    std::string command;  // the subcommand as it ran, e.g. "six --face +X --method mean4"
    DeviceInfo device;    // every field empty when the run failed before opening a device
    std::string serial;
    std::string tool_version;
    std::string timestamp;
};

nlohmann::json to_json(const DeviceInfo& device);
nlohmann::json to_json(const RecordHeader& header);
// The record's own serial, version, time and device make its header, with `command`.
nlohmann::json to_json(const CalibrationRecord& record, std::string_view command);
std::string render_table(const CalibrationRecord& record);

}  // namespace accelcal
