#include <unistd.h>

#include <fstream>

#include <catch2/catch_test_macros.hpp>

#include "device/stale_buffer.hpp"

using namespace accelcal;

namespace {

// A scratch sysfs, procfs and /dev: one device whose buffer reads `enabled`.
struct FakeSystem {
    explicit FakeSystem(const std::string& enabled) {
        base = std::filesystem::temp_directory_path() /
               ("stale-buffer-" + std::to_string(::getpid()) + "-" + std::to_string(++serial));
        std::filesystem::remove_all(base);
        roots = SystemRoots{base / "sys", base / "proc", base / "dev"};
        std::filesystem::create_directories(roots.sysfs_devices / "iio:device0" / "buffer");
        std::filesystem::create_directories(roots.dev);
        std::ofstream(roots.dev / "iio:device0") << "";
        std::ofstream(enable()) << enabled << "\n";
    }
    ~FakeSystem() { std::filesystem::remove_all(base); }

    std::filesystem::path enable() const {
        return roots.sysfs_devices / "iio:device0" / "buffer" / "enable";
    }
    std::string enable_text() const {
        std::ifstream in(enable());
        std::string line;
        std::getline(in, line);
        return line;
    }
    void add_process(int pid, const std::string& comm, const std::string& opened) {
        const auto dir = roots.proc / std::to_string(pid);
        std::filesystem::create_directories(dir / "fd");
        std::ofstream(dir / "comm") << comm << "\n";
        std::filesystem::create_symlink(opened, dir / "fd" / "3");
    }

    static inline int serial = 0;
    std::filesystem::path base;
    SystemRoots roots;
};

}  // namespace

TEST_CASE("a buffer left enabled by a dead run is disabled and said so", "[stale-buffer]") {
    FakeSystem sys("1");
    sys.add_process(300, "bash", "/dev/pts/0");
    auto note = recover_stale_buffer(sys.roots, "iio:device0", 100);
    REQUIRE(note.ok());
    CHECK(note->find("no longer exists") != std::string::npos);
    CHECK(sys.enable_text() == "0");
}

TEST_CASE("a buffer a live program holds is refused with its name", "[stale-buffer]") {
    FakeSystem sys("1");
    sys.add_process(4242, "iio_readdev", (sys.roots.dev / "iio:device0").string());
    auto note = recover_stale_buffer(sys.roots, "iio:device0", 100);
    REQUIRE_FALSE(note.ok());
    CHECK(note.error().message.find("pid 4242 (iio_readdev)") != std::string::npos);
    CHECK(sys.enable_text() == "1");
}

TEST_CASE("the run's own open of the device is not a holder", "[stale-buffer]") {
    FakeSystem sys("1");
    sys.add_process(100, "iio-accel-cal", (sys.roots.dev / "iio:device0").string());
    auto note = recover_stale_buffer(sys.roots, "iio:device0", 100);
    REQUIRE(note.ok());
    CHECK(sys.enable_text() == "0");
}

TEST_CASE("a disabled buffer is left alone", "[stale-buffer]") {
    FakeSystem sys("0");
    auto note = recover_stale_buffer(sys.roots, "iio:device0", 100);
    REQUIRE(note.ok());
    CHECK(note->empty());
    CHECK(sys.enable_text() == "0");
}
