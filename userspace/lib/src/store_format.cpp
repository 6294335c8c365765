#include "accelcal/store_format.hpp"

#include <cstdint>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "accelcal/conversions.hpp"

namespace accelcal {

namespace {

constexpr const char* calibration_format = "iio-accel-cal/calibration";
constexpr const char* six_state_format = "iio-accel-cal/six-state";
constexpr const char* flip_state_format = "iio-accel-cal/flip-state";
constexpr const char* unfinished_run_format = "iio-accel-cal/unfinished-run";

const char* pose_state_format(PoseStateKind kind) {
    return kind == PoseStateKind::flip ? flip_state_format : six_state_format;
}

std::string fnv1a_hex(const std::string& text) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (unsigned char c : text) {
        hash ^= c;
        hash *= 0x100000001b3ULL;
    }
    return fmt::format("{:016x}", hash);
}

std::string wrap(const char* format, const nlohmann::json& payload) {
    const std::string body = payload.dump();
    nlohmann::json doc{{"format", format},
                       {"version", store_format_version},
                       {"checksum", fnv1a_hex(body)},
                       {"payload", payload}};
    return doc.dump(2) + "\n";
}

Result<nlohmann::json> unwrap(std::string_view text, const char* format,
                              std::string_view expected_key) {
    const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        return make_error(ErrorKind::store, "not valid JSON (truncated or corrupt)");
    }
    if (!doc.contains("format") || doc["format"] != format) {
        return make_error(ErrorKind::store, fmt::format("not a {} file", format));
    }
    if (!doc.contains("version") || doc["version"] != store_format_version) {
        return make_error(
            ErrorKind::store,
            fmt::format("unsupported version (this tool reads version {})", store_format_version));
    }
    if (!doc.contains("payload") || !doc["payload"].is_object() || !doc.contains("checksum") ||
        doc["checksum"] != fnv1a_hex(doc["payload"].dump())) {
        return make_error(ErrorKind::store, "checksum mismatch (the file was altered or damaged)");
    }
    const nlohmann::json& payload = doc["payload"];
    if (!payload.contains("store_key") || !payload["store_key"].is_string()) {
        return make_error(ErrorKind::store, "no device identity");
    }
    // A calibration made through iiod is keyed by the station's URI too; its device_key is
    // the key the board itself uses, so a copy of the file restores on the board.
    const bool device_key_matches = payload.contains("device_key") &&
                                    payload["device_key"].is_string() &&
                                    payload["device_key"].get<std::string>() == expected_key;
    if (payload["store_key"].get<std::string>() != expected_key && !device_key_matches) {
        return make_error(ErrorKind::store,
                          fmt::format("belongs to device \"{}\", not \"{}\"",
                                      payload["store_key"].get<std::string>(), expected_key));
    }
    return payload;
}

Result<Triple> registers_from(const nlohmann::json& value) {
    if (!value.is_array() || value.size() != 3) {
        return make_error(ErrorKind::store, "calibbias must be three integers");
    }
    Triple out{};
    for (std::size_t i = 0; i < 3; ++i) {
        if (!value[i].is_number_integer()) {
            return make_error(ErrorKind::store, "calibbias must be three integers");
        }
        const long long lsb = value[i].get<long long>();
        if (lsb < off_register_min || lsb > off_register_max) {
            return make_error(ErrorKind::store, fmt::format("calibbias {} = {} is outside {}..{}",
                                                            axis_letter(static_cast<Axis>(i)), lsb,
                                                            off_register_min, off_register_max));
        }
        out[i] = static_cast<int>(lsb);
    }
    return out;
}

Result<Vec3> vec_from(const nlohmann::json& value, const char* what) {
    if (!value.is_array() || value.size() != 3) {
        return make_error(ErrorKind::store, fmt::format("{} must be three numbers", what));
    }
    Vec3 out{};
    for (std::size_t i = 0; i < 3; ++i) {
        if (!value[i].is_number()) {
            return make_error(ErrorKind::store, fmt::format("{} must be three numbers", what));
        }
        out[i] = value[i].get<double>();
    }
    return out;
}

std::string string_or_empty(const nlohmann::json& payload, const char* key) {
    return payload.contains(key) && payload[key].is_string() ? payload[key].get<std::string>()
                                                             : std::string{};
}

}  // namespace

std::string encode_calibration(const StoredCalibration& c) {
    nlohmann::json payload{
        {"store_key", c.store_key},
        {"device_key", c.device_key},
        {"procedure", c.procedure},
        {"serial", c.serial},
        {"saved_at", c.saved_at},
        {"calibbias_lsb", {c.calibbias_lsb[0], c.calibbias_lsb[1], c.calibbias_lsb[2]}}};
    if (c.sensitivity) {
        payload["sensitivity"] = {(*c.sensitivity)[0], (*c.sensitivity)[1], (*c.sensitivity)[2]};
    }
    return wrap(calibration_format, payload);
}

Result<StoredCalibration> decode_calibration(std::string_view text, std::string_view expected_key) {
    auto payload = unwrap(text, calibration_format, expected_key);
    if (!payload) {
        return payload.error();
    }
    StoredCalibration c;
    c.store_key = (*payload)["store_key"].get<std::string>();
    c.device_key = string_or_empty(*payload, "device_key");
    c.procedure = string_or_empty(*payload, "procedure");
    c.serial = string_or_empty(*payload, "serial");
    c.saved_at = string_or_empty(*payload, "saved_at");
    if (!payload->contains("calibbias_lsb")) {
        return make_error(ErrorKind::store, "no calibbias");
    }
    auto registers = registers_from((*payload)["calibbias_lsb"]);
    if (!registers) {
        return registers.error();
    }
    c.calibbias_lsb = *registers;
    if (payload->contains("sensitivity")) {
        auto sensitivity = vec_from((*payload)["sensitivity"], "sensitivity");
        if (!sensitivity) {
            return sensitivity.error();
        }
        c.sensitivity = *sensitivity;
    }
    return c;
}

std::string encode_six_state(const SixPositionState& s, PoseStateKind kind) {
    nlohmann::json faces = nlohmann::json::object();
    for (const Face& face : all_faces) {
        const std::size_t i = face_index(face);
        if (!s.faces.part_reading_g[i]) {
            continue;
        }
        const Vec3& r = *s.faces.part_reading_g[i];
        faces[face.name()] = {
            {"part_reading_g", {r[0], r[1], r[2]}},
            {"noise_g", {s.faces.noise_g[i][0], s.faces.noise_g[i][1], s.faces.noise_g[i][2]}},
            {"samples", s.faces.samples[i]}};
    }
    nlohmann::json payload{
        {"store_key", s.store_key},
        {"serial", s.serial},
        {"started_at", s.started_at},
        {"as_found_lsb", {s.as_found_lsb[0], s.as_found_lsb[1], s.as_found_lsb[2]}},
        {"counts_per_g", s.counts_per_g},
        {"faces", faces}};
    return wrap(pose_state_format(kind), payload);
}

Result<SixPositionState> decode_six_state(std::string_view text, std::string_view expected_key,
                                          PoseStateKind kind) {
    auto payload = unwrap(text, pose_state_format(kind), expected_key);
    if (!payload) {
        return payload.error();
    }
    SixPositionState s;
    s.store_key = (*payload)["store_key"].get<std::string>();
    s.serial = string_or_empty(*payload, "serial");
    s.started_at = string_or_empty(*payload, "started_at");
    auto as_found = registers_from(payload->value("as_found_lsb", nlohmann::json{}));
    if (!as_found) {
        return as_found.error();
    }
    s.as_found_lsb = *as_found;
    if (!payload->contains("counts_per_g") || !(*payload)["counts_per_g"].is_number_integer()) {
        return make_error(ErrorKind::store, "no counts_per_g");
    }
    s.counts_per_g = (*payload)["counts_per_g"].get<int>();
    const nlohmann::json faces = payload->value("faces", nlohmann::json::object());
    if (!faces.is_object()) {
        return make_error(ErrorKind::store, "faces must be an object");
    }
    for (const auto& [name, entry] : faces.items()) {
        const std::optional<Face> face = parse_face(name);
        if (!face || !entry.is_object()) {
            return make_error(ErrorKind::store, fmt::format("unknown face \"{}\"", name));
        }
        const std::size_t i = face_index(*face);
        auto reading = vec_from(entry.value("part_reading_g", nlohmann::json{}), "part_reading_g");
        auto noise = vec_from(entry.value("noise_g", nlohmann::json{}), "noise_g");
        if (!reading) {
            return reading.error();
        }
        if (!noise) {
            return noise.error();
        }
        s.faces.part_reading_g[i] = *reading;
        s.faces.noise_g[i] = *noise;
        if (!entry.contains("samples") || !entry["samples"].is_number_unsigned()) {
            return make_error(ErrorKind::store, fmt::format("face {}: no sample count", name));
        }
        s.faces.samples[i] = entry["samples"].get<std::size_t>();
    }
    return s;
}

std::string encode_unfinished_run(const UnfinishedRun& run) {
    const DeviceSettings& d = run.settings;
    nlohmann::json settings{{"scale", d.scale}, {"sampling_frequency", d.odr}};
    if (d.oversampling) {
        settings["oversampling_ratio"] = *d.oversampling;
    }
    if (d.low_noise) {
        settings["low_noise"] = *d.low_noise;
    }
    nlohmann::json payload{
        {"store_key", run.store_key},
        {"command", run.command},
        {"started_at", run.started_at},
        {"settings", settings},
        {"calibbias_lsb", {run.calibbias_lsb[0], run.calibbias_lsb[1], run.calibbias_lsb[2]}}};
    return wrap(unfinished_run_format, payload);
}

Result<UnfinishedRun> decode_unfinished_run(std::string_view text, std::string_view expected_key) {
    auto payload = unwrap(text, unfinished_run_format, expected_key);
    if (!payload) {
        return payload.error();
    }
    UnfinishedRun run;
    run.store_key = (*payload)["store_key"].get<std::string>();
    run.command = string_or_empty(*payload, "command");
    run.started_at = string_or_empty(*payload, "started_at");
    const nlohmann::json settings = payload->value("settings", nlohmann::json{});
    if (!settings.is_object() || !settings.contains("scale") || !settings["scale"].is_number() ||
        !settings.contains("sampling_frequency") || !settings["sampling_frequency"].is_number() ||
        settings["scale"].get<double>() <= 0.0 ||
        settings["sampling_frequency"].get<double>() <= 0.0) {
        return make_error(ErrorKind::store, "no valid scale and sampling_frequency");
    }
    run.settings.scale = settings["scale"].get<double>();
    run.settings.odr = settings["sampling_frequency"].get<double>();
    if (settings.contains("oversampling_ratio")) {
        if (!settings["oversampling_ratio"].is_number_integer()) {
            return make_error(ErrorKind::store, "oversampling_ratio must be an integer");
        }
        run.settings.oversampling = settings["oversampling_ratio"].get<int>();
    }
    if (settings.contains("low_noise")) {
        if (!settings["low_noise"].is_boolean()) {
            return make_error(ErrorKind::store, "low_noise must be true or false");
        }
        run.settings.low_noise = settings["low_noise"].get<bool>();
    }
    auto registers = registers_from(payload->value("calibbias_lsb", nlohmann::json{}));
    if (!registers) {
        return registers.error();
    }
    run.calibbias_lsb = *registers;
    return run;
}

std::string store_file_stem(std::string_view store_key) {
    std::string stem;
    for (char c : store_key) {
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
        stem += safe ? c : '_';
    }
    if (stem.empty() || stem[0] == '.') {
        stem.insert(stem.begin(), '_');
    }
    return stem;
}

}  // namespace accelcal
