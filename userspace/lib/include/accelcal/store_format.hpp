// The contents of the calibration store's files: encoding and validation, no file access.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "accelcal/result.hpp"
#include "accelcal/solvers.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

constexpr int store_format_version = 1;

struct StoredCalibration {
    std::string store_key;
    // The key the device has on its own machine (label, else bus and address, else name):
    // differs from store_key for a board calibrated through iiod.
    std::string device_key;
    std::string procedure;
    std::string serial;
    std::string saved_at;
    Triple calibbias_lsb{};
    // The part cannot hold sensitivities, so the store keeps them for the application.
    std::optional<Vec3> sensitivity;
};

std::string encode_calibration(const StoredCalibration& calibration);
// Refuses text that is not a store file, has another version, a bad checksum, out-of-range
// registers, or belongs to another device than `expected_key`.
Result<StoredCalibration> decode_calibration(std::string_view text, std::string_view expected_key);

// What has been measured of each face, indexed by face_index: the average with the OFF
// registers taken out, its per-sample noise and its sample count. Six-position keeps it
// through one operator run and, in SixPositionState, from one fixture call to the next.
struct MeasuredFaces {
    SixFaceReadings part_reading_g{};
    std::array<Vec3, 6> noise_g{};
    std::array<std::size_t, 6> samples{};

    void keep(std::size_t face, const Vec3& part_reading, const Vec3& noise, std::size_t count) {
        part_reading_g[face] = part_reading;
        noise_g[face] = noise;
        samples[face] = count;
    }
};

// Six-position fixture mode measures one face per command; this carries the faces between them.
struct SixPositionState {
    std::string store_key;
    // The board the faces so far belong to, when --serial named it: a fixture's next board
    // must not inherit them.
    std::string serial;
    std::string started_at;
    Triple as_found_lsb{};
    int counts_per_g = 0;
    MeasuredFaces faces;
};

// flat --flip --pose 1 keeps its pose the same way: the slot of the face that was up
// holds it. Each kind has its own format name, so neither reads the other's file.
enum class PoseStateKind { six, flip };

std::string encode_six_state(const SixPositionState& state,
                             PoseStateKind kind = PoseStateKind::six);
Result<SixPositionState> decode_six_state(std::string_view text, std::string_view expected_key,
                                          PoseStateKind kind = PoseStateKind::six);

// The settings a procedure changes and puts back.
struct DeviceSettings {
    double scale = 0.0;
    double odr = 0.0;
    std::optional<int> oversampling;
    std::optional<bool> low_noise;
    bool operator==(const DeviceSettings&) const = default;
};

// The device as a run found it, on disk until the run has put it back or saved a new
// calibration: a run killed before its guards act (SIGKILL, a crash, the station losing
// power) is undone by the next run from this.
struct UnfinishedRun {
    std::string store_key;
    std::string command;
    std::string started_at;
    DeviceSettings settings;
    Triple calibbias_lsb{};
};

std::string encode_unfinished_run(const UnfinishedRun& run);
Result<UnfinishedRun> decode_unfinished_run(std::string_view text, std::string_view expected_key);

// A file name for a store key: the key with anything but [A-Za-z0-9._-] replaced.
std::string store_file_stem(std::string_view store_key);

}  // namespace accelcal
