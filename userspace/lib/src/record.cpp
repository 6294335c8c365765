#include "accelcal/record.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "accelcal/conversions.hpp"

namespace accelcal {

namespace {

nlohmann::json vec_json(const Vec3& v) {
    return nlohmann::json::array({v[0], v[1], v[2]});
}
nlohmann::json mg_json(const Vec3& v) {
    return nlohmann::json::array({v[0] * 1e3, v[1] * 1e3, v[2] * 1e3});
}
nlohmann::json triple_json(const Triple& t) {
    return nlohmann::json::array({t[0], t[1], t[2]});
}

// The two axes other than the face's, by letter: {"X": ..., "Y": ...} with +Z up.
nlohmann::json horizontal_json(const Vec3& v, const Face& face, double scale) {
    nlohmann::json out = nlohmann::json::object();
    for (Axis axis : all_axes) {
        if (axis != face.axis) {
            out[std::string(1, axis_letter(axis))] = v[index(axis)] * scale;
        }
    }
    return out;
}

std::string horizontal_text(const Vec3& v, const Face& face, double scale, const char* unit) {
    std::string out;
    for (Axis axis : all_axes) {
        if (axis != face.axis) {
            out += fmt::format("{}{} {:+.3f} {}", out.empty() ? "" : ", ", axis_letter(axis),
                               v[index(axis)] * scale, unit);
        }
    }
    return out;
}

}  // namespace

nlohmann::json to_json(const DeviceInfo& device) {
    return {{"id", device.id},
            {"name", device.name},
            {"label", device.label},
            {"bus_address", device.bus_address},
            {"store_key", device.store_key}};
}

nlohmann::json to_json(const RecordHeader& header) {
    return {{"schema_version", record_schema_version}, {"command", header.command},
            {"device", to_json(header.device)},        {"serial", header.serial},
            {"tool_version", header.tool_version},     {"timestamp", header.timestamp}};
}

nlohmann::json to_json(const CalibrationRecord& r, std::string_view command) {
    nlohmann::json doc = to_json(
        RecordHeader{std::string(command), r.device, r.serial, r.tool_version, r.timestamp});
    doc["procedure"] = r.procedure;
    doc["counts_per_g"] = r.counts_per_g;
    doc["as_found"] = {
        {"calibbias_lsb", triple_json(r.as_found_lsb)},
        {"calibbias_mg",
         mg_json({r.as_found_lsb[0] / off_lsb_per_g, r.as_found_lsb[1] / off_lsb_per_g,
                  r.as_found_lsb[2] / off_lsb_per_g})},
        {"offset_mg", mg_json(r.as_found_offset_g)},
        {"offset_counts", vec_json(static_cast<double>(r.counts_per_g) * r.as_found_offset_g)},
        {"part_offset_mg", mg_json(r.part_offset_g)}};
    if (r.as_left_lsb) {
        const Triple& t = *r.as_left_lsb;
        doc["as_left"] = {{"calibbias_lsb", triple_json(t)},
                          {"calibbias_mg", mg_json({t[0] / off_lsb_per_g, t[1] / off_lsb_per_g,
                                                    t[2] / off_lsb_per_g})}};
    }
    if (r.residual_g) {
        doc["residual_mg"] = mg_json(*r.residual_g);
    }
    doc["noise_mg"] = mg_json(r.noise_g);
    doc["samples_per_face"] = r.samples_per_face;
    doc["device_time_s"] = r.device_time_s;
    doc["waiting_time_s"] = r.waiting_time_s;
    if (r.six) {
        doc["six_position"] = {
            {"offset_mean_of_zero_g_faces_mg", mg_json(r.six->offset_mean_of_zero_g_faces)},
            {"offset_midpoint_mg", mg_json(r.six->offset_midpoint)},
            {"sensitivity", vec_json(r.six->sensitivity)},
            {"gain_error_pct", vec_json(100.0 * r.six->gain_error())}};
    }
    if (r.lsq) {
        nlohmann::json matrix = nlohmann::json::array();
        for (const Vec3& row : r.lsq->model.matrix) {
            matrix.push_back(vec_json(row));
        }
        doc["least_squares"] = {{"matrix", matrix},
                                {"offset_mg", mg_json(r.lsq->model.offset)},
                                {"residual_rms_mg", r.lsq->residual_rms_g * 1e3},
                                {"residual_max_mg", r.lsq->residual_max_g * 1e3},
                                {"orientations", r.lsq->orientations}};
    }
    if (r.flat_face) {
        doc["horizontal_offset_mg"] = horizontal_json(r.part_offset_g, *r.flat_face, 1e3);
    }
    if (r.flip && r.flat_face) {
        doc["table_tilt"] = {{"mg", horizontal_json(r.flip->tilt_g, *r.flat_face, 1e3)},
                             {"deg", horizontal_json(r.flip->tilt_axis_deg, *r.flat_face, 1.0)},
                             {"total_deg", r.flip->tilt_deg}};
    }
    nlohmann::json faces = nlohmann::json::array();
    for (const FaceAverage& f : r.faces) {
        faces.push_back({{"face", f.face},
                         {"mean_g", vec_json(f.mean_g)},
                         {"noise_mg", mg_json(f.noise_g)},
                         {"samples", f.samples}});
    }
    doc["faces"] = faces;
    nlohmann::json checks = nlohmann::json::array();
    for (const LimitCheck& c : r.checks) {
        checks.push_back(
            {{"name", c.name}, {"value", c.value}, {"limit", c.limit}, {"pass", c.pass}});
    }
    doc["checks"] = checks;
    doc["notes"] = r.notes;
    doc["pass"] = r.pass;
    doc["failure"] = r.failure;
    return doc;
}

std::string render_table(const CalibrationRecord& r) {
    std::string out;
    auto line = [&out](const std::string& text) { out += text + "\n"; };
    // The failure, when there is one, and the result: the last lines of every table.
    auto verdict = [&] {
        if (!r.failure.empty()) {
            line("failure: " + r.failure);
        }
        line(r.pass ? "result: PASS" : "result: FAIL");
    };
    line(fmt::format("{} on {} ({}), {} counts/g, serial {}", r.procedure, r.device.name,
                     r.device.store_key, r.counts_per_g, r.serial.empty() ? "-" : r.serial));
    line(fmt::format("{:<24}{:>12}{:>12}{:>12}", "", "X", "Y", "Z"));
    auto row_d = [&](const std::string& name, const Vec3& v, const char* format) {
        line(fmt::format("{:<24}", name) + fmt::format(fmt::runtime(format), v[0]) +
             fmt::format(fmt::runtime(format), v[1]) + fmt::format(fmt::runtime(format), v[2]));
    };
    auto row_i = [&](const std::string& name, const Triple& t) {
        line(fmt::format("{:<24}{:>12}{:>12}{:>12}", name, t[0], t[1], t[2]));
    };
    for (const FaceAverage& f : r.faces) {
        row_d(fmt::format("face {} average g", f.face), f.mean_g, "{:>12.5f}");
    }
    if (r.procedure == "six --face" || r.procedure == "flat --flip --pose 1") {
        // One face of six, or flip's first pose: no offset yet, only what was measured.
        row_d("noise mg (1 sigma)", 1e3 * r.noise_g, "{:>12.3f}");
        line(fmt::format("samples per face: {}", r.samples_per_face));
        for (const std::string& note : r.notes) {
            line("note: " + note);
        }
        verdict();
        return out;
    }
    row_d("as-found offset counts", static_cast<double>(r.counts_per_g) * r.as_found_offset_g,
          "{:>12.2f}");
    row_d("as-found offset mg", 1e3 * r.as_found_offset_g, "{:>12.2f}");
    row_i("as-found register LSB", r.as_found_lsb);
    row_d("part offset mg", 1e3 * r.part_offset_g, "{:>12.2f}");
    if (r.as_left_lsb) {
        row_i("as-left register LSB", *r.as_left_lsb);
        const Triple& t = *r.as_left_lsb;
        row_d("as-left register mg",
              {off_lsb_to_mg(t[0]), off_lsb_to_mg(t[1]), off_lsb_to_mg(t[2])}, "{:>12.2f}");
    }
    if (r.residual_g) {
        row_d("residual mg", 1e3 * *r.residual_g, "{:>12.3f}");
        row_d("residual counts", static_cast<double>(r.counts_per_g) * *r.residual_g, "{:>12.2f}");
    }
    row_d("noise mg (1 sigma)", 1e3 * r.noise_g, "{:>12.3f}");
    if (r.six) {
        row_d("offset 4-face mean mg", 1e3 * r.six->offset_mean_of_zero_g_faces, "{:>12.2f}");
        row_d("offset midpoint mg", 1e3 * r.six->offset_midpoint, "{:>12.2f}");
        row_d("sensitivity g/g", r.six->sensitivity, "{:>12.5f}");
        row_d("gain error %", 100.0 * r.six->gain_error(), "{:>12.3f}");
    }
    if (r.lsq) {
        row_d("lsq offset mg", 1e3 * r.lsq->model.offset, "{:>12.2f}");
        row_d("lsq scale",
              {r.lsq->model.matrix[0][0], r.lsq->model.matrix[1][1], r.lsq->model.matrix[2][2]},
              "{:>12.5f}");
        line(fmt::format("{:<24}{:>12.3f} mg rms, {:.3f} mg max over {} orientations",
                         "lsq residual", r.lsq->residual_rms_g * 1e3, r.lsq->residual_max_g * 1e3,
                         r.lsq->orientations));
    }
    if (r.flat_face) {
        line("taken as offset on the horizontal axes: " +
             horizontal_text(r.part_offset_g, *r.flat_face, 1e3, "mg"));
    }
    if (r.flip && r.flat_face) {
        line(fmt::format("table tilt (cancelled): {} ({}), {:.3f} deg in all",
                         horizontal_text(r.flip->tilt_g, *r.flat_face, 1e3, "mg"),
                         horizontal_text(r.flip->tilt_axis_deg, *r.flat_face, 1.0, "deg"),
                         r.flip->tilt_deg));
    }
    line(fmt::format("samples per face: {}", r.samples_per_face));
    for (const std::string& note : r.notes) {
        line("note: " + note);
    }
    for (const LimitCheck& c : r.checks) {
        line(fmt::format("{:<24}{:>12.3f} <= {:<10.3f} {}", c.name, c.value, c.limit,
                         c.pass ? "pass" : "FAIL"));
    }
    verdict();
    return out;
}

}  // namespace accelcal
