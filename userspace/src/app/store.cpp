#include "app/store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace accelcal {

namespace {

Error store_error(const std::filesystem::path& path, const std::string& what) {
    return make_error(ErrorKind::store, fmt::format("{}: {}", path.string(), what));
}

// Closes the descriptor however the write ends.
class FileDescriptor {
  public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() {
        if (fd_ >= 0) {
            ::close(fd_);
        }
    }
    int get() const { return fd_; }
    int release_and_close() {
        const int rc = ::close(fd_);
        fd_ = -1;
        return rc;
    }

  private:
    int fd_;
};

}  // namespace

std::filesystem::path CalibrationStore::calibration_path(const std::string& key) const {
    return directory_ / (store_file_stem(key) + ".json");
}

std::filesystem::path CalibrationStore::six_state_path(const std::string& key,
                                                       PoseStateKind kind) const {
    return directory_ / (store_file_stem(key) +
                         (kind == PoseStateKind::flip ? ".flip-state.json" : ".six-state.json"));
}

void CalibrationStore::sync_directory() const {
    FileDescriptor dir(::open(directory_.c_str(), O_RDONLY | O_DIRECTORY));
    if (dir.get() >= 0) {
        (void)::fsync(dir.get());
    }
}

Result<void> CalibrationStore::ensure_directory() const {
    std::error_code ec;
    std::filesystem::create_directories(directory_, ec);
    if (ec) {
        return store_error(directory_, "cannot create the store directory: " + ec.message());
    }
    return success();
}

Result<std::optional<std::string>> CalibrationStore::read_if_present(
    const std::filesystem::path& path) const {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        return std::optional<std::string>{};
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return store_error(path, std::string("cannot read: ") + std::strerror(errno));
    }
    std::ostringstream text;
    text << in.rdbuf();
    return std::optional<std::string>(text.str());
}

Result<void> CalibrationStore::replace_atomically(const std::filesystem::path& path,
                                                  const std::string& text) const {
    if (auto r = ensure_directory(); !r) {
        return r;
    }
    std::string temp = (directory_ / ("." + path.filename().string() + ".XXXXXX")).string();
    FileDescriptor fd(::mkstemp(temp.data()));
    if (fd.get() < 0) {
        return store_error(path,
                           std::string("cannot create a temporary file: ") + std::strerror(errno));
    }
    auto fail = [&](const char* step) {
        const std::string reason = std::strerror(errno);
        ::unlink(temp.c_str());
        return store_error(path, fmt::format("{}: {}", step, reason));
    };
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd.get(), text.data() + written, text.size() - written);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            return fail("write");
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd.get()) != 0) {
        return fail("fsync");
    }
    if (fd.release_and_close() != 0) {
        return fail("close");
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        return fail("rename");
    }
    // The rename itself is durable only once the directory is synced.
    sync_directory();
    return success();
}

Result<std::optional<StoredCalibration>> CalibrationStore::load(const std::string& key) const {
    const auto path = calibration_path(key);
    auto text = read_if_present(path);
    if (!text) {
        return text.error();
    }
    if (!*text) {
        return std::optional<StoredCalibration>{};
    }
    auto decoded = decode_calibration(**text, key);
    if (!decoded) {
        return store_error(
            path, "refused: " + decoded.error().message + "; move it away to calibrate again");
    }
    return std::optional<StoredCalibration>(std::move(decoded).value());
}

Result<void> CalibrationStore::save(const StoredCalibration& calibration) const {
    return replace_atomically(calibration_path(calibration.store_key),
                              encode_calibration(calibration));
}

Result<std::optional<SixPositionState>> CalibrationStore::load_six_state(const std::string& key,
                                                                         PoseStateKind kind) const {
    const auto path = six_state_path(key, kind);
    auto text = read_if_present(path);
    if (!text) {
        return text.error();
    }
    if (!*text) {
        return std::optional<SixPositionState>{};
    }
    auto decoded = decode_six_state(**text, key, kind);
    if (!decoded) {
        return store_error(
            path, "refused: " + decoded.error().message + "; discard it with `" +
                      (kind == PoseStateKind::flip ? "flat --flip --clear" : "six --clear") + "`");
    }
    return std::optional<SixPositionState>(std::move(decoded).value());
}

Result<void> CalibrationStore::save_six_state(const SixPositionState& state,
                                              PoseStateKind kind) const {
    return replace_atomically(six_state_path(state.store_key, kind), encode_six_state(state, kind));
}

Result<void> CalibrationStore::clear_six_state(const std::string& key, PoseStateKind kind) const {
    return remove_if_present(six_state_path(key, kind));
}

Result<void> CalibrationStore::remove_if_present(const std::filesystem::path& path) const {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    if (ec) {
        return store_error(path, "cannot remove: " + ec.message());
    }
    // As with a save, the removal lasts through a power loss only once the directory is synced.
    sync_directory();
    return success();
}

std::filesystem::path CalibrationStore::unfinished_run_path(const std::string& key) const {
    return directory_ / (store_file_stem(key) + ".unfinished-run.json");
}

Result<std::optional<UnfinishedRun>> CalibrationStore::load_unfinished_run(
    const std::string& key) const {
    const auto path = unfinished_run_path(key);
    auto text = read_if_present(path);
    if (!text) {
        return text.error();
    }
    if (!*text) {
        return std::optional<UnfinishedRun>{};
    }
    auto decoded = decode_unfinished_run(**text, key);
    if (!decoded) {
        return store_error(path, "refused: " + decoded.error().message +
                                     "; check the device's settings and calibbias, then "
                                     "remove the file");
    }
    return std::optional<UnfinishedRun>(std::move(decoded).value());
}

Result<void> CalibrationStore::save_unfinished_run(const UnfinishedRun& run) const {
    return replace_atomically(unfinished_run_path(run.store_key), encode_unfinished_run(run));
}

Result<void> CalibrationStore::clear_unfinished_run(const std::string& key) const {
    return remove_if_present(unfinished_run_path(key));
}

}  // namespace accelcal
