#include <filesystem>
#include <fstream>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "app/recovery.hpp"
#include "app/safety.hpp"
#include "device/abandoned_buffer.hpp"
#include "device/fake_device.hpp"
#include "temp_dir.hpp"

using namespace accelcal;
using Catch::Matchers::ContainsSubstring;

namespace {

std::string read_line(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    return line;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

// A sysfs, /dev and /proc of one IIO device whose buffer is enabled.
struct FakeSystem {
    TempDir root;
    std::filesystem::path sysfs = root.path() / "sys";
    std::filesystem::path dev = root.path() / "dev";
    std::filesystem::path proc = root.path() / "proc";
    std::filesystem::path enable = sysfs / "iio:device0" / "buffer" / "enable";

    FakeSystem() {
        write_file(enable, "1\n");
        write_file(dev / "iio:device0", "");
        write_file(proc / "7" / "comm", "sh\n");
        std::filesystem::create_directories(proc / "7" / "fd");
        std::filesystem::create_symlink(dev / "null", proc / "7" / "fd" / "0");
    }
    void add_holder(int pid, const std::string& command) {
        const auto dir = proc / std::to_string(pid);
        write_file(dir / "comm", command + "\n");
        std::filesystem::create_directories(dir / "fd");
        std::filesystem::create_symlink(dev / "iio:device0", dir / "fd" / "3");
    }
    Result<std::optional<std::string>> release() const {
        return release_abandoned_local_buffer("iio:device0", sysfs, dev, proc);
    }
};

// The user's settings, different from every one a procedure uses.
void set_user_settings(FakeDevice& device) {
    REQUIRE(device.set_sampling_frequency(12.5));
    REQUIRE(device.set_oversampling_ratio(16));
    REQUIRE(device.set_calibbias(Axis::x, 5));
    REQUIRE(device.set_calibbias(Axis::y, -7));
    REQUIRE(device.set_calibbias(Axis::z, 9));
}

// What a run does to the device before it is killed: calibration settings, two of three
// registers written.
void change_like_a_killed_run(FakeDevice& device) {
    auto scales = device.scale_available();
    REQUIRE(scales);
    REQUIRE(device.set_scale(scales->front()));
    REQUIRE(device.set_sampling_frequency(800));
    REQUIRE(device.set_low_noise(true));
    REQUIRE(device.set_calibbias(Axis::x, -40));
    REQUIRE(device.set_calibbias(Axis::y, 22));
}

constexpr const char* started_at = "2026-12-17T10:00:00Z";

// A station's store and a board with the user's settings.
struct Station {
    TempDir dir;
    CalibrationStore store{dir.path()};
    FakeDevice device;

    Station() { set_user_settings(device); }
    // A run that changes the device and is killed: its journal is never closed.
    void killed_run(const std::string& command) {
        auto journal = RunJournal::begin(store, device, command, started_at);
        REQUIRE(journal);
        change_like_a_killed_run(device);
    }
    std::filesystem::path journal_path() const {
        return store.unfinished_run_path(device.info().store_key);
    }
};

}  // namespace

TEST_CASE("a buffer left enabled with no holder is disabled, and said so") {
    FakeSystem system;
    auto released = system.release();
    REQUIRE(released);
    REQUIRE(released->has_value());
    CHECK_THAT(**released, ContainsSubstring("iio:device0"));
    CHECK(read_line(system.enable) == "0");
}

TEST_CASE("a buffer a live program holds is refused, naming it, and stays enabled") {
    FakeSystem system;
    system.add_holder(4242, "iio_readdev");
    auto released = system.release();
    REQUIRE_FALSE(released);
    CHECK(released.error().kind == ErrorKind::usage);
    CHECK_THAT(released.error().message, ContainsSubstring("pid 4242 (iio_readdev)"));
    CHECK(read_line(system.enable) == "1");
}

TEST_CASE("a buffer that is off, or absent, is left alone") {
    FakeSystem system;
    write_file(system.enable, "0\n");
    auto released = system.release();
    REQUIRE(released);
    CHECK_FALSE(released->has_value());
    auto absent =
        release_abandoned_local_buffer("iio:device9", system.sysfs, system.dev, system.proc);
    REQUIRE(absent);
    CHECK_FALSE(absent->has_value());
}

TEST_CASE("a killed run's settings and registers are put back by the next run") {
    Station station;
    auto found = read_settings(station.device);
    REQUIRE(found);
    station.killed_run("flat");
    REQUIRE(std::filesystem::exists(station.journal_path()));
    station.device.buffer_left_enabled = true;
    auto recovered = recover_unfinished_run(station.store, station.device);
    REQUIRE(recovered);
    REQUIRE(recovered->size() == 2);
    CHECK_THAT((*recovered)[0], ContainsSubstring("buffer"));
    CHECK_THAT((*recovered)[1], ContainsSubstring("flat run started at 2026-12-17T10:00:00Z"));
    CHECK_THAT((*recovered)[1], ContainsSubstring("as-found calibbias 5 -7 9 is back"));
    CHECK(read_settings(station.device).value() == *found);
    CHECK(station.device.calibbias().value() == Triple{5, -7, 9});
    CHECK_FALSE(std::filesystem::exists(station.journal_path()));
    // Nothing left to do the second time.
    auto again = recover_unfinished_run(station.store, station.device);
    REQUIRE(again);
    CHECK(again->empty());
}

TEST_CASE("a run killed after its save keeps the calibration it saved") {
    Station station;
    station.killed_run("flat");
    REQUIRE(station.device.set_calibbias(Axis::z, 3));
    StoredCalibration saved;
    saved.store_key = station.device.info().store_key;
    saved.procedure = "flat";
    saved.saved_at = started_at;
    saved.calibbias_lsb = {-40, 22, 3};
    REQUIRE(station.store.save(saved));
    auto recovered = recover_unfinished_run(station.store, station.device);
    REQUIRE(recovered);
    REQUIRE(recovered->size() == 1);
    CHECK_THAT(recovered->front(), ContainsSubstring("saved and stays"));
    CHECK(station.device.calibbias().value() == Triple{-40, 22, 3});
    CHECK(station.device.sampling_frequency().value() == 12.5);
}

TEST_CASE("an older saved calibration does not stop the rollback of a killed run") {
    Station station;
    StoredCalibration older;
    older.store_key = station.device.info().store_key;
    older.saved_at = "2026-12-16T09:00:00Z";
    older.calibbias_lsb = {-40, 22, 9};
    REQUIRE(station.store.save(older));
    station.killed_run("six");
    auto recovered = recover_unfinished_run(station.store, station.device);
    REQUIRE(recovered);
    CHECK(station.device.calibbias().value() == Triple{5, -7, 9});
}

TEST_CASE("a corrupt journal is refused and nothing is changed") {
    Station station;
    station.killed_run("flat");
    std::ofstream(station.journal_path(), std::ios::app) << "garbage";
    station.device.buffer_left_enabled = true;
    auto recovered = recover_unfinished_run(station.store, station.device);
    REQUIRE_FALSE(recovered);
    CHECK(recovered.error().kind == ErrorKind::store);
    CHECK_THAT(recovered.error().message, ContainsSubstring(station.journal_path().string()));
    CHECK(station.device.buffer_left_enabled);
    CHECK(station.device.calibbias().value() == Triple{-40, 22, 9});
    CHECK(std::filesystem::exists(station.journal_path()));
}

TEST_CASE("a live holder of the buffer stops the run before anything changes") {
    Station station;
    station.device.buffer_left_enabled = true;
    station.device.buffer_holder = "pid 99 (iio_readdev)";
    auto recovered = recover_unfinished_run(station.store, station.device);
    REQUIRE_FALSE(recovered);
    CHECK_THAT(recovered.error().message, ContainsSubstring("pid 99 (iio_readdev)"));
    CHECK(station.device.buffer_left_enabled);
}

TEST_CASE("a finished run removes its journal only when the device is as found or saved") {
    Station station;
    {
        auto journal = RunJournal::begin(station.store, station.device, "verify", started_at);
        REQUIRE(journal);
        CHECK(std::filesystem::exists(station.journal_path()));
        CHECK_FALSE(journal->close().has_value());
        CHECK_FALSE(std::filesystem::exists(station.journal_path()));
    }
    auto journal = RunJournal::begin(station.store, station.device, "flat", started_at);
    REQUIRE(journal);
    // A rollback that could not finish: the next run must still see the journal.
    REQUIRE(station.device.set_sampling_frequency(800));
    const auto kept = journal->close();
    REQUIRE(kept.has_value());
    CHECK_THAT(*kept, ContainsSubstring("settings are not as found"));
    CHECK(std::filesystem::exists(station.journal_path()));
}
