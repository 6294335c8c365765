// The small interface the procedures use to reach an accelerometer. Backends: libiio
// (iio_backend.cpp, the only file that includes <iio.h>) and a fake for the tests.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/record.hpp"
#include "accelcal/result.hpp"
#include "accelcal/vec3.hpp"

namespace accelcal {

enum class SamplingPath { buffer, raw_reads };

// Receives one sample in output counts; an error stops the sampling and is returned.
using SampleSink = std::function<Result<void>(const Triple& counts)>;

class AccelDevice {
  public:
    virtual ~AccelDevice() = default;

    virtual const DeviceInfo& info() const = 0;

    // m/s^2 per count, as IIO reports it.
    virtual Result<double> scale() = 0;
    virtual Result<std::vector<double>> scale_available() = 0;
    virtual Result<void> set_scale(double scale) = 0;

    virtual Result<double> sampling_frequency() = 0;
    virtual Result<std::vector<double>> sampling_frequency_available() = 0;
    virtual Result<void> set_sampling_frequency(double hz) = 0;

    // Drivers without the attribute report has_oversampling() false.
    virtual bool has_oversampling() = 0;
    virtual Result<int> oversampling_ratio() = 0;
    virtual Result<std::vector<int>> oversampling_ratio_available() = 0;
    virtual Result<void> set_oversampling_ratio(int ratio) = 0;

    // The part's LNOISE mode, where the driver exposes it (this project's driver does,
    // as in_accel_low_noise_en; mainline does not).
    virtual bool has_low_noise() = 0;
    virtual Result<bool> low_noise() = 0;
    virtual Result<void> set_low_noise(bool enabled) = 0;

    // OFF register values, -128..127 LSB of 1/512 g.
    virtual Result<Triple> calibbias() = 0;
    virtual Result<void> set_calibbias(Axis axis, int lsb) = 0;

    virtual Result<Triple> raw() = 0;

    // `count` consecutive samples, through a buffer where the device has one.
    virtual Result<void> sample(std::size_t count, const SampleSink& sink) = 0;
    virtual SamplingPath sampling_path() const = 0;
    // Why sampling fell back to raw reads, if it did.
    virtual std::string sampling_note() const { return {}; }

    // A program killed while capturing leaves the device's buffer enabled, and the driver
    // then refuses every settings change. Disables a buffer whose holder no longer exists
    // and says so; a buffer that a live program holds is an error naming that program.
    virtual Result<std::optional<std::string>> release_abandoned_buffer() = 0;
};

class DeviceContext {
  public:
    virtual ~DeviceContext() = default;
    virtual std::vector<DeviceInfo> accelerometers() = 0;
    // By id, name or label; an empty selector means the only accelerometer there is.
    virtual Result<std::unique_ptr<AccelDevice>> open(std::string_view selector) = 0;
};

// `local:` or `ip:HOST[:PORT]` or any other libiio URI. Through a transport (`ip:`,
// `usb:`, `serial:`) the store key starts with the URI, and ends with `serial` when one
// is given: a station reaches many boards at one address, and each must keep its own
// file, lock and state.
Result<std::unique_ptr<DeviceContext>> open_iio_context(const std::string& uri,
                                                        const std::string& serial = {});

// label, else bus and address, else name.
std::string stable_store_key(const DeviceInfo& info);
// The store key of a device reached through `remote_uri` (empty: the local machine): the
// URI, the stable key, and the board's serial when one is given.
std::string board_store_key(const DeviceInfo& info, const std::string& remote_uri,
                            const std::string& serial);

}  // namespace accelcal
