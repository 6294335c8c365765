#include <fmt/format.h>

#include "accelcal/store_format.hpp"
#include "device/device.hpp"

namespace accelcal {

std::string stable_store_key(const DeviceInfo& info) {
    // An IIO id (iio:deviceN) follows probe order, so it is never part of the key.
    if (!info.label.empty()) {
        return store_file_stem("label-" + info.label);
    }
    if (!info.bus_address.empty()) {
        return store_file_stem(fmt::format("{}-{}", info.name, info.bus_address));
    }
    return store_file_stem("name-" + info.name);
}

std::string board_store_key(const DeviceInfo& info, const std::string& remote_uri,
                            const std::string& serial) {
    // Locally the store lives with the board and the boot unit restores it without a
    // serial, so the key stays the device's.
    if (remote_uri.empty()) {
        return stable_store_key(info);
    }
    std::string key = remote_uri + "-" + stable_store_key(info);
    if (!serial.empty()) {
        key += "-serial-" + serial;
    }
    return store_file_stem(key);
}

}  // namespace accelcal
