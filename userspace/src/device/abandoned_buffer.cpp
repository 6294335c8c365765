#include "device/abandoned_buffer.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>

#include <fmt/format.h>

namespace accelcal {

namespace {

bool all_digits(std::string_view text) {
    return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

std::string first_line(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    return line;
}

std::string describe(const std::vector<BufferHolder>& holders) {
    std::string text;
    for (const BufferHolder& h : holders) {
        text += fmt::format("{}pid {} ({})", text.empty() ? "" : ", ", h.pid, h.command);
    }
    return text;
}

}  // namespace

std::vector<BufferHolder> processes_holding(const std::filesystem::path& node,
                                            const std::filesystem::path& proc) {
    std::vector<BufferHolder> holders;
    const std::string self = std::to_string(::getpid());
    std::error_code ec;
    for (const auto& process : std::filesystem::directory_iterator(proc, ec)) {
        const std::string pid = process.path().filename().string();
        if (!all_digits(pid) || pid == self) {
            continue;
        }
        // A process may exit, or hide its fds from us, while we look: skip it.
        std::error_code fd_ec;
        for (const auto& fd : std::filesystem::directory_iterator(process.path() / "fd", fd_ec)) {
            std::error_code link_ec;
            if (std::filesystem::read_symlink(fd.path(), link_ec) == node) {
                holders.push_back({std::stoi(pid), first_line(process.path() / "comm")});
                break;
            }
        }
    }
    return holders;
}

Result<std::optional<std::string>> release_abandoned_local_buffer(
    const std::string& id, const std::filesystem::path& sysfs, const std::filesystem::path& dev,
    const std::filesystem::path& proc) {
    const auto enable = sysfs / id / "buffer" / "enable";
    std::error_code ec;
    if (!std::filesystem::exists(enable, ec) || first_line(enable) != "1") {
        return std::optional<std::string>{};
    }
    // Programs that take the buffer through the chardev's buffer-fd ioctl and then close
    // the node are not seen here; libiio 0.x keeps the node open while it captures.
    const std::vector<BufferHolder> holders = processes_holding(dev / id, proc);
    if (!holders.empty()) {
        return make_error(
            ErrorKind::usage,
            fmt::format("the buffer of {} is in use by {}: stop it first", id, describe(holders)));
    }
    std::ofstream out(enable);
    out << "0\n";
    out.flush();
    if (!out) {
        return make_error(ErrorKind::device,
                          fmt::format("the buffer of {} was left enabled by a program that no "
                                      "longer runs, and disabling it failed: {}",
                                      id, std::strerror(errno)));
    }
    return std::optional<std::string>(
        fmt::format("the buffer of {} was left enabled by a program that no longer runs "
                    "(a killed run?): disabled it",
                    id));
}

}  // namespace accelcal
