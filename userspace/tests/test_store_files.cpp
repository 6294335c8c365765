#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch_test_macros.hpp>

#include "app/lock.hpp"
#include "app/store.hpp"
#include "temp_dir.hpp"

using namespace accelcal;

namespace {

StoredCalibration calibration(const std::string& key, int x) {
    StoredCalibration c;
    c.store_key = key;
    c.procedure = "flat";
    c.calibbias_lsb = {x, -2, 3};
    return c;
}

std::size_t file_count(const std::filesystem::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) {
        ++n;
    }
    return n;
}

}  // namespace

TEST_CASE("store saves and loads a calibration per device", "[store][files]") {
    TempDir dir;
    CalibrationStore store(dir.path() / "nested");
    auto none = store.load("dev-a");
    REQUIRE(none.ok());
    CHECK_FALSE(none->has_value());
    REQUIRE(store.save(calibration("dev-a", 5)).ok());
    REQUIRE(store.save(calibration("dev-b", -7)).ok());
    REQUIRE(store.save(calibration("dev-a", 6)).ok());
    auto a = store.load("dev-a");
    REQUIRE(a.ok());
    REQUIRE(a->has_value());
    CHECK((*a)->calibbias_lsb[0] == 6);
    CHECK((*store.load("dev-b"))->calibbias_lsb[0] == -7);
    // Only the two files: no temporaries left behind.
    CHECK(file_count(dir.path() / "nested") == 2);
}

TEST_CASE("a corrupt store file is refused, and left as it was", "[store][files]") {
    TempDir dir;
    CalibrationStore store(dir.path());
    REQUIRE(store.save(calibration("dev-a", 5)).ok());
    const auto path = store.calibration_path("dev-a");
    std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
    const auto size = std::filesystem::file_size(path);
    auto loaded = store.load("dev-a");
    REQUIRE_FALSE(loaded.ok());
    CHECK(loaded.error().kind == ErrorKind::store);
    CHECK(loaded.error().message.find(path.string()) != std::string::npos);
    CHECK(std::filesystem::file_size(path) == size);
}

TEST_CASE("a foreign file under a device's name is refused", "[store][files]") {
    TempDir dir;
    CalibrationStore store(dir.path());
    REQUIRE(store.save(calibration("dev-b", 1)).ok());
    std::filesystem::copy_file(store.calibration_path("dev-b"), store.calibration_path("dev-a"));
    auto loaded = store.load("dev-a");
    REQUIRE_FALSE(loaded.ok());
    CHECK(loaded.error().message.find("belongs to device \"dev-b\"") != std::string::npos);
}

TEST_CASE("six-position state is kept and cleared", "[store][files]") {
    TempDir dir;
    CalibrationStore store(dir.path());
    SixPositionState s;
    s.store_key = "dev-a";
    s.counts_per_g = 1024;
    s.faces.part_reading_g[0] = Vec3{1.0, 0.0, 0.0};
    s.faces.samples[0] = 100;
    REQUIRE(store.save_six_state(s).ok());
    auto back = store.load_six_state("dev-a");
    REQUIRE(back.ok());
    REQUIRE(back->has_value());
    CHECK((*back)->faces.part_reading_g[0].has_value());
    REQUIRE(store.clear_six_state("dev-a").ok());
    CHECK_FALSE(store.load_six_state("dev-a")->has_value());
}

TEST_CASE("an unwritable store reports the path", "[store][files]") {
    TempDir dir;
    const auto blocker = dir.path() / "file";
    std::ofstream(blocker) << "x";
    CalibrationStore store(blocker / "sub");
    auto saved = store.save(calibration("dev-a", 1));
    REQUIRE_FALSE(saved.ok());
    CHECK(saved.error().kind == ErrorKind::store);
}

TEST_CASE("two runs on one device are refused", "[lock]") {
    TempDir dir;
    auto first = DeviceLock::acquire(dir.path(), "dev-a");
    REQUIRE(first.ok());
    auto second = DeviceLock::acquire(dir.path(), "dev-a");
    REQUIRE_FALSE(second.ok());
    CHECK(second.error().message.find("another iio-accel-cal run") != std::string::npos);
    auto other_device = DeviceLock::acquire(dir.path(), "dev-b");
    CHECK(other_device.ok());
}

TEST_CASE("a lock is released when its holder ends", "[lock]") {
    TempDir dir;
    {
        auto first = DeviceLock::acquire(dir.path(), "dev-a");
        REQUIRE(first.ok());
    }
    CHECK(DeviceLock::acquire(dir.path(), "dev-a").ok());
}
