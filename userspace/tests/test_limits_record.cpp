#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <nlohmann/json.hpp>

#include "accelcal/limits.hpp"
#include "accelcal/record.hpp"

using namespace accelcal;

TEST_CASE("limits parse from JSON", "[limits]") {
    auto limits = parse_limits(R"({"offset_mg": 100, "residual_mg": 1.25})");
    REQUIRE(limits.ok());
    CHECK(limits->max_offset_mg == 100.0);
    CHECK(limits->max_residual_mg == 1.25);
    CHECK(limits->max_noise_mg == Limits{}.max_noise_mg);
}

TEST_CASE("bad limits are refused with the reason", "[limits]") {
    CHECK(parse_limits("{").error().message.find("not a JSON object") != std::string::npos);
    CHECK(parse_limits("[1]").error().kind == ErrorKind::usage);
    CHECK(parse_limits(R"({"ofset_mg": 1})").error().message.find("ofset_mg") != std::string::npos);
    CHECK_FALSE(parse_limits(R"({"noise_mg": "5"})").ok());
    CHECK_FALSE(parse_limits(R"({"noise_mg": -1})").ok());
}

TEST_CASE("limit checks pass and fail", "[limits]") {
    Limits limits;
    limits.max_residual_mg = 1.0;
    Measurements m;
    m.offset_g = {0.02, -0.05, 0.01};
    m.noise_g = {0.001, 0.001, 0.002};
    m.residual_g = Vec3{0.0003, -0.0012, 0.0};
    auto checks = check_limits(m, limits);
    REQUIRE(checks.size() == 3);
    CHECK(checks[0].name == "offset_mg");
    CHECK(checks[0].value == Catch::Approx(50.0));
    CHECK(checks[0].pass);
    CHECK(checks[2].name == "residual_mg");
    CHECK_FALSE(checks[2].pass);
    CHECK_FALSE(all_pass(checks));
    m.residual_g = Vec3{0.0003, -0.0009, 0.0};
    m.sensitivity = Vec3{1.01, 0.94, 1.0};
    checks = check_limits(m, limits);
    REQUIRE(checks.size() == 4);
    CHECK(checks[3].value == Catch::Approx(6.0));
    CHECK_FALSE(checks[3].pass);
}

TEST_CASE("flat's horizontal offset and flip's tilt have limits of their own", "[limits]") {
    auto limits = parse_limits(R"({"horizontal_offset_mg": 30, "tilt_deg": 0.2})");
    REQUIRE(limits.ok());
    Measurements m;
    m.horizontal_offset_g = 0.031;
    m.tilt_deg = 0.15;
    auto checks = check_limits(m, *limits);
    REQUIRE(checks.size() == 4);
    CHECK(checks[2].name == "horizontal_offset_mg");
    CHECK(checks[2].value == Catch::Approx(31.0));
    CHECK_FALSE(checks[2].pass);
    CHECK(checks[3].name == "tilt_deg");
    CHECK(checks[3].pass);
    m.tilt_deg = 0.3;
    CHECK_FALSE(check_limits(m, *limits)[3].pass);
    // Off unless asked: the register's reach, and a tilt no flat table has.
    CHECK(Limits{}.max_horizontal_offset_mg == 250.0);
    CHECK_FALSE(parse_limits(R"({"tilt_deg": 0})").ok());
}

TEST_CASE("a record renders as JSON and as a table", "[record]") {
    CalibrationRecord r;
    r.procedure = "flat";
    r.tool_version = "0.1.0";
    r.serial = "SN42";
    r.device.name = "mma8452";
    r.device.store_key = "i2c-3-0x1c";
    r.counts_per_g = 1024;
    r.as_found_lsb = {1, 2, 3};
    r.as_left_lsb = Triple{-5, 4, -9};
    r.as_found_offset_g = {0.01, -0.008, 0.02};
    r.residual_g = Vec3{0.0002, -0.0004, 0.0};
    r.faces.push_back({"+Z", {0.01, -0.008, 1.02}, {0.001, 0.001, 0.001}, 256});
    r.checks.push_back({"residual_mg", 0.4, 1.5, true});
    r.pass = true;
    const nlohmann::json doc = to_json(r, "flat --face +Z");
    CHECK(doc["schema_version"] == record_schema_version);
    CHECK(doc["command"] == "flat --face +Z");
    CHECK(doc["device"] == to_json(r.device));
    CHECK(doc["serial"] == "SN42");
    CHECK(doc["as_left"]["calibbias_lsb"][2] == -9);
    CHECK(doc["as_left"]["calibbias_mg"][2].get<double>() == Catch::Approx(-17.578125));
    CHECK(doc["as_found"]["offset_counts"][0].get<double>() == Catch::Approx(10.24));
    CHECK(doc["faces"][0]["samples"] == 256);
    CHECK(doc["pass"] == true);
    const std::string table = render_table(r);
    CHECK(table.find("as-left register LSB") != std::string::npos);
    CHECK(table.find("result: PASS") != std::string::npos);
}

TEST_CASE("every kind of record starts with the same header", "[record]") {
    RecordHeader header{"restore --if-present", {}, "SN7", "0.1.0", "2026-12-13T21:08:23Z"};
    header.device.id = "iio:device1";
    header.device.store_key = "board-accel";
    const nlohmann::json doc = to_json(header);
    CHECK(doc["schema_version"] == 2);
    CHECK(doc["command"] == "restore --if-present");
    CHECK(doc["device"]["id"] == "iio:device1");
    CHECK(doc["device"]["store_key"] == "board-accel");
    CHECK(doc["serial"] == "SN7");
    CHECK(doc["timestamp"] == "2026-12-13T21:08:23Z");

    // A run that failed before opening a device still has a device object, of empty strings,
    // so a reader never meets a second shape.
    const nlohmann::json none = to_json(RecordHeader{});
    REQUIRE(none["device"].is_object());
    for (const char* key : {"id", "name", "label", "bus_address", "store_key"}) {
        CHECK(none["device"][key] == "");
    }

    CalibrationRecord r;
    r.device = header.device;
    r.serial = header.serial;
    r.tool_version = header.tool_version;
    r.timestamp = header.timestamp;
    const nlohmann::json record = to_json(r, header.command);
    for (const auto& [key, value] : doc.items()) {
        CHECK(record[key] == value);
    }
}
