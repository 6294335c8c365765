#include <catch2/catch_test_macros.hpp>
#include <nlohmann/json.hpp>

#include "accelcal/store_format.hpp"
#include "device/device.hpp"

using namespace accelcal;

namespace {

StoredCalibration sample_calibration() {
    StoredCalibration c;
    c.store_key = "label-imu0";
    c.procedure = "six";
    c.serial = "SN7";
    c.saved_at = "2026-12-13T18:00:00Z";
    c.calibbias_lsb = {-128, 127, -3};
    c.sensitivity = Vec3{1.01, 0.99, 1.002};
    return c;
}

}  // namespace

TEST_CASE("stored calibration round trip", "[store]") {
    const std::string text = encode_calibration(sample_calibration());
    auto back = decode_calibration(text, "label-imu0");
    REQUIRE(back.ok());
    CHECK(back->calibbias_lsb == Triple{-128, 127, -3});
    CHECK(back->serial == "SN7");
    REQUIRE(back->sensitivity.has_value());
    CHECK((*back->sensitivity)[1] == 0.99);
}

TEST_CASE("corrupt store files are refused", "[store]") {
    const std::string text = encode_calibration(sample_calibration());
    SECTION("truncated") {
        auto r = decode_calibration(text.substr(0, text.size() / 2), "label-imu0");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().kind == ErrorKind::store);
        CHECK(r.error().message.find("corrupt") != std::string::npos);
    }
    SECTION("a value altered by hand") {
        std::string altered = text;
        const auto at = altered.find("-3");
        REQUIRE(at != std::string::npos);
        altered.replace(at, 2, "-4");
        auto r = decode_calibration(altered, "label-imu0");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("checksum") != std::string::npos);
    }
    SECTION("another version") {
        nlohmann::json doc = nlohmann::json::parse(text);
        doc["version"] = 2;
        CHECK(decode_calibration(doc.dump(), "label-imu0").error().message.find("version") !=
              std::string::npos);
    }
    SECTION("not a store file at all") {
        CHECK(decode_calibration(R"({"hello": 1})", "label-imu0").error().message.find("not a") !=
              std::string::npos);
    }
    SECTION("out-of-range register with a valid checksum") {
        StoredCalibration bad = sample_calibration();
        bad.calibbias_lsb[1] = 128;
        auto r = decode_calibration(encode_calibration(bad), "label-imu0");
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("calibbias Y = 128") != std::string::npos);
    }
}

TEST_CASE("a calibration made through iiod restores under the board's own key", "[store]") {
    StoredCalibration c = sample_calibration();
    c.store_key = "ip_10.0.0.1-label-imu0-serial-SN7";
    c.device_key = "label-imu0";
    const std::string text = encode_calibration(c);
    CHECK(decode_calibration(text, "ip_10.0.0.1-label-imu0-serial-SN7").ok());
    CHECK(decode_calibration(text, "label-imu0").ok());
    CHECK_FALSE(decode_calibration(text, "label-imu1").ok());
}

TEST_CASE("a foreign store file is refused", "[store]") {
    auto r = decode_calibration(encode_calibration(sample_calibration()), "i2c-3-0x1d");
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.find("belongs to device \"label-imu0\"") != std::string::npos);
}

TEST_CASE("six-position state round trip", "[store]") {
    SixPositionState s;
    s.store_key = "i2c-3-0x1c";
    s.serial = "SN12";
    s.as_found_lsb = {4, 0, -2};
    s.counts_per_g = 4096;
    s.faces.part_reading_g[face_index({Axis::x, -1})] = Vec3{-0.99, 0.01, 0.02};
    s.faces.noise_g[face_index({Axis::x, -1})] = {0.001, 0.001, 0.002};
    s.faces.samples[face_index({Axis::x, -1})] = 300;
    auto back = decode_six_state(encode_six_state(s), "i2c-3-0x1c");
    REQUIRE(back.ok());
    CHECK(back->as_found_lsb == Triple{4, 0, -2});
    CHECK(back->serial == "SN12");
    CHECK(back->counts_per_g == 4096);
    CHECK(back->faces.part_reading_g[face_index({Axis::x, -1})].has_value());
    CHECK_FALSE(back->faces.part_reading_g[face_index({Axis::x, +1})].has_value());
    CHECK(back->faces.samples[face_index({Axis::x, -1})] == 300);
    CHECK_FALSE(decode_six_state(encode_six_state(s), "other").ok());
    CHECK_FALSE(decode_six_state(encode_calibration(sample_calibration()), "label-imu0").ok());
}

TEST_CASE("flip's pose 1 and six's faces never read each other's file", "[store]") {
    SixPositionState s;
    s.store_key = "i2c-3-0x1c";
    s.counts_per_g = 4096;
    s.faces.part_reading_g[face_index({Axis::z, +1})] = Vec3{0.03, -0.01, 1.01};
    const std::string flip_text = encode_six_state(s, PoseStateKind::flip);
    auto back = decode_six_state(flip_text, "i2c-3-0x1c", PoseStateKind::flip);
    REQUIRE(back.ok());
    CHECK(back->faces.part_reading_g[face_index({Axis::z, +1})].has_value());
    CHECK_FALSE(decode_six_state(flip_text, "i2c-3-0x1c").ok());
    CHECK_FALSE(decode_six_state(encode_six_state(s), "i2c-3-0x1c", PoseStateKind::flip).ok());
}

TEST_CASE("store file names are safe", "[store]") {
    CHECK(store_file_stem("i2c-3/0x1c") == "i2c-3_0x1c");
    CHECK(store_file_stem("../etc") == "_.._etc");
    CHECK(store_file_stem("") == "_");
}

TEST_CASE("one store key per board: the URI of a remote context and its serial", "[store]") {
    DeviceInfo imu;
    imu.name = "mma8451";
    imu.label = "imu0";
    const std::string local = board_store_key(imu, "", "SN1");
    // Locally the boot unit restores without a serial: the key is the device's.
    CHECK(local == stable_store_key(imu));
    const std::string a = board_store_key(imu, "ip:10.0.0.1", "");
    const std::string b = board_store_key(imu, "ip:10.0.0.2", "");
    CHECK(a != b);
    CHECK(a != local);
    CHECK(board_store_key(imu, "ip:10.0.0.1", "SN1") != board_store_key(imu, "ip:10.0.0.1", "SN2"));
    CHECK(board_store_key(imu, "ip:10.0.0.1", "SN1") != a);
    CHECK(store_file_stem(a) == a);
}
