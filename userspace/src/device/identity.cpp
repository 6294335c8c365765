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

}  // namespace accelcal
