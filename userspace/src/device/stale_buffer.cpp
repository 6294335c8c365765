#include "device/stale_buffer.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace accelcal {

namespace {

std::string first_line(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    return line;
}

bool all_digits(const std::string& text) {
    return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
}

// The buffer's enable file: buffer/ on every kernel, buffer0/ beside it on newer ones.
std::filesystem::path enable_file(const SystemRoots& roots, const std::string& device_id) {
    return roots.sysfs_devices / device_id / "buffer" / "enable";
}

}  // namespace

std::vector<BufferHolder> buffer_holders(const SystemRoots& roots, const std::string& device_id,
                                         int self_pid) {
    std::vector<BufferHolder> out;
    const std::filesystem::path node = roots.dev / device_id;
    std::error_code ec;
    for (const auto& process : std::filesystem::directory_iterator(roots.proc, ec)) {
        const std::string name = process.path().filename().string();
        if (!all_digits(name) || std::stoi(name) == self_pid) {
            continue;
        }
        std::error_code fd_ec;
        for (const auto& fd : std::filesystem::directory_iterator(process.path() / "fd", fd_ec)) {
            std::error_code link_ec;
            const auto target = std::filesystem::read_symlink(fd.path(), link_ec);
            if (!link_ec && target == node) {
                out.push_back(BufferHolder{std::stoi(name), first_line(process.path() / "comm")});
                break;
            }
        }
    }
    return out;
}

Result<std::string> recover_stale_buffer(const SystemRoots& roots, const std::string& device_id,
                                         int self_pid) {
    const std::filesystem::path enable = enable_file(roots, device_id);
    if (first_line(enable) != "1") {
        return std::string{};
    }
    const std::vector<BufferHolder> holders = buffer_holders(roots, device_id, self_pid);
    if (!holders.empty()) {
        std::string names;
        for (const BufferHolder& h : holders) {
            names += fmt::format("{}pid {} ({})", names.empty() ? "" : ", ", h.pid, h.command);
        }
        return make_error(ErrorKind::device,
                          fmt::format("{}'s buffer is in use by {}: stop it and run again; "
                                      "nothing was changed",
                                      device_id, names));
    }
    std::ofstream out(enable);
    out << "0\n";
    out.flush();
    if (!out) {
        return make_error(ErrorKind::device,
                          fmt::format("{}'s buffer was left enabled by a run that no longer "
                                      "exists, and disabling it ({}) failed",
                                      device_id, enable.string()));
    }
    return fmt::format(
        "{}'s buffer was left enabled by a run that no longer exists (killed?): disabled it",
        device_id);
}

}  // namespace accelcal
