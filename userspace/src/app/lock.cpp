#include "app/lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "accelcal/store_format.hpp"

namespace accelcal {

Result<DeviceLock> DeviceLock::acquire(const std::filesystem::path& directory,
                                       const std::string& key) {
    std::error_code ec;
    std::filesystem::create_directories(directory, ec);
    const auto path = directory / (store_file_stem(key) + ".lock");
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
        return make_error(ErrorKind::store, fmt::format("cannot open the lock file {}: {}",
                                                        path.string(), std::strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int saved = errno;
        ::close(fd);
        if (saved == EWOULDBLOCK) {
            return make_error(ErrorKind::usage,
                              fmt::format("another iio-accel-cal run holds device {} (lock {})",
                                          key, path.string()));
        }
        return make_error(ErrorKind::store,
                          fmt::format("cannot lock {}: {}", path.string(), std::strerror(saved)));
    }
    return DeviceLock(fd);
}

DeviceLock::~DeviceLock() {
    if (fd_ >= 0) {
        ::close(fd_);
    }
}

}  // namespace accelcal
