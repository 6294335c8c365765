// libiio 0.24 backend. The only file that includes <iio.h>: a libiio 1.x port changes this
// file alone.
#include <iio.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "device/abandoned_buffer.hpp"
#include "device/device.hpp"
#include "device/stderr_capture.hpp"

namespace accelcal {

namespace {

struct ContextDeleter {
    void operator()(iio_context* ctx) const { iio_context_destroy(ctx); }
};
using ContextPtr = std::shared_ptr<iio_context>;

struct BufferDeleter {
    void operator()(iio_buffer* buffer) const { iio_buffer_destroy(buffer); }
};
using BufferPtr = std::unique_ptr<iio_buffer, BufferDeleter>;

// Over iiod, destroying a buffer only asks the server to close it, which it does in its
// own thread: for a moment the driver is still buffered and refuses attribute access
// with EBUSY. Locally the close is synchronous and this never waits.
template <typename Access>
auto retry_while_busy(Access access) {
    constexpr auto grace = std::chrono::seconds(2);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    auto rc = access();
    while (rc == -EBUSY && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        rc = access();
    }
    return rc;
}

std::string errno_text(long code) {
    std::array<char, 256> text{};
    iio_strerror(static_cast<int>(code < 0 ? -code : code), text.data(), text.size());
    return text.data();
}

Error device_error(const std::string& what, long code) {
    return make_error(ErrorKind::device, fmt::format("{}: {}", what, errno_text(code)));
}

std::vector<std::string> split_words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> words;
    std::string word;
    while (in >> word) {
        words.push_back(word);
    }
    return words;
}

Result<double> parse_double(const std::string& text, const std::string& what) {
    try {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        return value;
    } catch (const std::exception&) {
        return make_error(ErrorKind::device, fmt::format("{}: \"{}\" is not a number", what, text));
    }
}

// The sysfs parent of a local IIO device is its bus client, e.g. .../i2c-3/3-001c/iio:device0.
std::string local_bus_address(const std::string& device_id) {
    std::error_code ec;
    const auto target =
        std::filesystem::canonical(std::filesystem::path("/sys/bus/iio/devices") / device_id, ec);
    if (ec) {
        return {};
    }
    const std::string client = target.parent_path().filename().string();
    static const std::regex i2c_client(R"(^(\d+)-([0-9a-fA-F]{4})$)");
    std::smatch match;
    if (std::regex_match(client, match, i2c_client)) {
        return fmt::format("i2c-{}-0x{}", match[1].str(), match[2].str().substr(2));
    }
    return client.rfind("iio:", 0) == 0 ? std::string{} : client;
}

class IioAccelDevice : public AccelDevice {
  public:
    IioAccelDevice(ContextPtr context, iio_device* device, std::array<iio_channel*, 3> channels,
                   DeviceInfo info, bool local)
        : context_(std::move(context)),
          device_(device),
          channels_(channels),
          info_(std::move(info)),
          local_(local) {}

    const DeviceInfo& info() const override { return info_; }

    Result<double> scale() override { return read_number("scale"); }
    Result<std::vector<double>> scale_available() override {
        return available_numbers("scale_available");
    }
    Result<void> set_scale(double scale) override { return write_listed("scale", scale); }

    Result<double> sampling_frequency() override { return read_number("sampling_frequency"); }
    Result<std::vector<double>> sampling_frequency_available() override {
        return available_numbers("sampling_frequency_available");
    }
    Result<void> set_sampling_frequency(double hz) override {
        return write_listed("sampling_frequency", hz);
    }

    bool has_oversampling() override { return find_attr("oversampling_ratio").has_value(); }
    Result<int> oversampling_ratio() override {
        auto value = read_number("oversampling_ratio");
        if (!value) {
            return value.error();
        }
        return static_cast<int>(std::lround(*value));
    }
    Result<std::vector<int>> oversampling_ratio_available() override {
        auto values = available_numbers("oversampling_ratio_available");
        if (!values) {
            return values.error();
        }
        std::vector<int> out;
        for (double v : *values) {
            out.push_back(static_cast<int>(std::lround(v)));
        }
        return out;
    }
    Result<void> set_oversampling_ratio(int ratio) override {
        return write_listed("oversampling_ratio", ratio);
    }

    bool has_low_noise() override { return find_attr("low_noise_en").has_value(); }
    Result<bool> low_noise() override {
        auto value = read_number("low_noise_en");
        if (!value) {
            return value.error();
        }
        return *value != 0.0;
    }
    Result<void> set_low_noise(bool enabled) override {
        const std::optional<AttrRef> attr = find_attr("low_noise_en");
        if (!attr) {
            return make_error(ErrorKind::device, "no attribute low_noise_en");
        }
        const char* text = enabled ? "1" : "0";
        const ssize_t rc = retry_while_busy([&] {
            return attr->channel ? iio_channel_attr_write(attr->channel, attr->name.c_str(), text)
                                 : iio_device_attr_write(device_, attr->name.c_str(), text);
        });
        if (rc < 0) {
            return device_error(fmt::format("writing low_noise_en = {}", text), rc);
        }
        return success();
    }

    Result<Triple> calibbias() override { return read_channels("calibbias"); }
    Result<void> set_calibbias(Axis axis, int lsb) override {
        const auto rc = retry_while_busy([&] {
            return iio_channel_attr_write_longlong(channels_[index(axis)], "calibbias", lsb);
        });
        if (rc < 0) {
            return device_error(fmt::format("writing calibbias {} = {}", axis_letter(axis), lsb),
                                rc);
        }
        stale_samples_ = stale_samples_after_write;
        return success();
    }
    Result<Triple> raw() override { return read_channels("raw"); }

    Result<void> sample(std::size_t count, const SampleSink& sink) override {
        std::size_t stale = std::exchange(stale_samples_, 0);
        auto fresh = [&](const Triple& s) -> Result<void> {
            if (stale > 0) {
                --stale;
                return success();
            }
            return sink(s);
        };
        return sample_fresh(count + stale, fresh);
    }
    SamplingPath sampling_path() const override { return path_; }
    std::string sampling_note() const override { return fallback_reason_; }

    Result<std::optional<std::string>> release_abandoned_buffer() override {
        if (!local_) {
            // iiod closes the buffer of a client whose connection drops, so a killed remote
            // run leaves none behind; another live client's buffer shows as EBUSY later.
            return std::optional<std::string>{};
        }
        return release_abandoned_local_buffer(info_.id);
    }

  private:
    // A driver that writes OFF_x in standby (mainline's) leaves the part's last conversion,
    // made with the old offset, in its data registers, and the first trigger of the next
    // capture reads it: at a 70 mg correction one such sample in a 64-sample stillness
    // window reads as 9 mg of noise. The first conversions after a calibbias write are
    // dropped, 2.5 ms at 800 Hz.
    static constexpr std::size_t stale_samples_after_write = 2;

    Result<void> sample_fresh(std::size_t count, const SampleSink& sink) {
        if (path_ == SamplingPath::buffer) {
            std::size_t delivered = 0;
            auto counted = [&](const Triple& s) -> Result<void> {
                ++delivered;
                return sink(s);
            };
            auto through_buffer = sample_buffer(count, counted);
            if (through_buffer || delivered > 0 ||
                through_buffer.error().kind != ErrorKind::device) {
                return through_buffer;
            }
            // The buffer never produced a sample (no trigger, no interrupt wired): fall back.
            path_ = SamplingPath::raw_reads;
            fallback_reason_ = through_buffer.error().message;
        }
        return sample_raw(count, sink);
    }

    // An attribute of the accel channels (shared by type) or, failing that, of the device,
    // where drivers put e.g. in_accel_scale_available.
    struct AttrRef {
        iio_channel* channel;  // null: a device attribute
        std::string name;
    };

    std::optional<AttrRef> find_attr(const std::string& name) const {
        if (iio_channel_find_attr(channels_[0], name.c_str()) != nullptr) {
            return AttrRef{channels_[0], name};
        }
        for (const std::string& candidate : {name, "in_accel_" + name}) {
            if (iio_device_find_attr(device_, candidate.c_str()) != nullptr) {
                return AttrRef{nullptr, candidate};
            }
        }
        return std::nullopt;
    }

    Result<std::string> read_text(const std::string& name) const {
        const std::optional<AttrRef> attr = find_attr(name);
        if (!attr) {
            return make_error(ErrorKind::device,
                              fmt::format("{} has no attribute {}", info_.name, name));
        }
        std::array<char, 1024> text{};
        const ssize_t rc =
            attr->channel
                ? iio_channel_attr_read(attr->channel, attr->name.c_str(), text.data(), text.size())
                : iio_device_attr_read(device_, attr->name.c_str(), text.data(), text.size());
        if (rc < 0) {
            return device_error(fmt::format("reading {}", name), rc);
        }
        return std::string(text.data());
    }

    Result<double> read_number(const std::string& name) const {
        auto text = read_text(name);
        if (!text) {
            return text.error();
        }
        return parse_double(*text, name);
    }

    Result<std::vector<double>> available_numbers(const std::string& name) const {
        auto text = read_text(name);
        if (!text) {
            return text.error();
        }
        std::vector<double> values;
        for (const std::string& word : split_words(*text)) {
            auto value = parse_double(word, name);
            if (!value) {
                return value.error();
            }
            values.push_back(*value);
        }
        return values;
    }

    // Writes the listed spelling of `value`, so no float formatting can miss the driver's
    // table entry.
    Result<void> write_listed(const std::string& name, double value) {
        auto text = read_text(name + "_available");
        if (!text) {
            return text.error();
        }
        std::string chosen;
        for (const std::string& word : split_words(*text)) {
            auto listed = parse_double(word, name);
            if (listed && std::fabs(*listed - value) <= 1e-6 * std::max(1.0, std::fabs(value))) {
                chosen = word;
            }
        }
        if (chosen.empty()) {
            return make_error(ErrorKind::usage,
                              fmt::format("{} {} is not one of: {}", name, value, *text));
        }
        const std::optional<AttrRef> attr = find_attr(name);
        if (!attr) {
            return make_error(ErrorKind::device, fmt::format("no attribute {}", name));
        }
        const ssize_t rc = retry_while_busy([&] {
            return attr->channel
                       ? iio_channel_attr_write(attr->channel, attr->name.c_str(), chosen.c_str())
                       : iio_device_attr_write(device_, attr->name.c_str(), chosen.c_str());
        });
        if (rc < 0) {
            return device_error(fmt::format("writing {} = {}", name, chosen), rc);
        }
        return success();
    }

    Result<Triple> read_channels(const char* attr) const {
        Triple out{};
        for (Axis axis : all_axes) {
            long long value = 0;
            const auto rc = retry_while_busy([&] {
                return iio_channel_attr_read_longlong(channels_[index(axis)], attr, &value);
            });
            if (rc < 0) {
                return device_error(fmt::format("reading {} {}", axis_letter(axis), attr), rc);
            }
            out[index(axis)] = static_cast<int>(value);
        }
        return out;
    }

    // The driver's data-ready trigger is named "<name>-dev<N>" after iio:deviceN.
    void attach_trigger() {
        const iio_device* current = nullptr;
        if (iio_device_get_trigger(device_, &current) == 0 && current != nullptr) {
            return;
        }
        const std::string number = info_.id.substr(info_.id.find_first_of("0123456789"));
        const std::string wanted = fmt::format("{}-dev{}", info_.name, number);
        const unsigned int n = iio_context_get_devices_count(context_.get());
        for (unsigned int i = 0; i < n; ++i) {
            const iio_device* candidate = iio_context_get_device(context_.get(), i);
            const char* name = iio_device_get_name(candidate);
            if (iio_device_is_trigger(candidate) && name != nullptr && wanted == name) {
                (void)iio_device_set_trigger(device_, candidate);
                return;
            }
        }
    }

    Result<void> sample_buffer(std::size_t count, const SampleSink& sink) {
        attach_trigger();
        const unsigned int n = iio_device_get_channels_count(device_);
        for (unsigned int i = 0; i < n; ++i) {
            iio_channel_disable(iio_device_get_channel(device_, i));
        }
        for (iio_channel* channel : channels_) {
            if (!iio_channel_is_scan_element(channel)) {
                return make_error(ErrorKind::device, "the accel channels are not scan elements");
            }
            iio_channel_enable(channel);
        }
        double odr = 50.0;
        if (auto rate = sampling_frequency(); rate && *rate > 0.0) {
            odr = *rate;
        }
        const std::size_t chunk =
            std::clamp<std::size_t>(static_cast<std::size_t>(odr / 8), 4, 128);
        const auto timeout_ms = static_cast<unsigned int>(std::max(2000.0, 4000.0 * chunk / odr));
        (void)iio_context_set_timeout(context_.get(), timeout_ms);
        // libiio 0.x warns "High-speed mode not enabled" at every buffer it opens on a
        // driver without the mmap interface, which is nearly all of them: once is enough.
        StderrCapture libiio_messages;
        BufferPtr buffer(iio_device_create_buffer(device_, std::min(chunk, count), false));
        const int create_errno = errno;
        pass_on_new_lines(libiio_messages.finish(), libiio_lines_seen_);
        if (!buffer) {
            return device_error("creating a buffer", create_errno);
        }
        std::size_t delivered = 0;
        while (delivered < count) {
            const ssize_t got = iio_buffer_refill(buffer.get());
            if (got < 0) {
                return device_error("reading the buffer", got);
            }
            const auto step = iio_buffer_step(buffer.get());
            auto* end = static_cast<char*>(iio_buffer_end(buffer.get()));
            std::array<char*, 3> at{};
            for (std::size_t i = 0; i < 3; ++i) {
                at[i] = static_cast<char*>(iio_buffer_first(buffer.get(), channels_[i]));
            }
            while (at[0] < end && delivered < count) {
                Triple counts{};
                for (std::size_t i = 0; i < 3; ++i) {
                    counts[i] = convert(channels_[i], at[i]);
                    at[i] += step;
                }
                ++delivered;
                auto accepted = sink(counts);
                if (!accepted) {
                    return accepted;
                }
            }
        }
        return success();
    }

    static int convert(const iio_channel* channel, const void* source) {
        const iio_data_format* format = iio_channel_get_data_format(channel);
        std::array<unsigned char, 8> storage{};
        iio_channel_convert(channel, storage.data(), source);
        switch (format->length) {
            case 8: {
                std::int8_t v;
                std::memcpy(&v, storage.data(), 1);
                return v;
            }
            case 16: {
                std::int16_t v;
                std::memcpy(&v, storage.data(), 2);
                return v;
            }
            case 32: {
                std::int32_t v;
                std::memcpy(&v, storage.data(), 4);
                return v;
            }
            default: {
                std::int64_t v;
                std::memcpy(&v, storage.data(), 8);
                return static_cast<int>(v);
            }
        }
    }

    // One sample per output data period: faster raw reads would repeat samples.
    Result<void> sample_raw(std::size_t count, const SampleSink& sink) {
        double odr = 50.0;
        if (auto rate = sampling_frequency(); rate && *rate > 0.0) {
            odr = *rate;
        }
        const auto period = std::chrono::duration<double>(1.0 / odr);
        auto next = std::chrono::steady_clock::now();
        for (std::size_t k = 0; k < count; ++k) {
            std::this_thread::sleep_until(next);
            next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
            auto counts = raw();
            if (!counts) {
                return counts.error();
            }
            auto accepted = sink(*counts);
            if (!accepted) {
                return accepted;
            }
        }
        return success();
    }

    ContextPtr context_;
    iio_device* device_;
    std::array<iio_channel*, 3> channels_;
    DeviceInfo info_;
    bool local_;
    SamplingPath path_ = SamplingPath::buffer;
    std::string fallback_reason_;
    std::size_t stale_samples_ = 0;
    std::set<std::string> libiio_lines_seen_;
};

std::optional<std::array<iio_channel*, 3>> accel_channels(iio_device* device) {
    std::array<iio_channel*, 3> channels{};
    const std::array<const char*, 3> ids{"accel_x", "accel_y", "accel_z"};
    for (std::size_t i = 0; i < 3; ++i) {
        channels[i] = iio_device_find_channel(device, ids[i], false);
        if (channels[i] == nullptr) {
            return std::nullopt;
        }
    }
    return channels;
}

// Where a context's devices are, for their store keys: empty for the local machine.
struct ContextIdentity {
    std::string remote_uri;
    std::string serial;
};

DeviceInfo describe(iio_device* device, bool local, const ContextIdentity& identity) {
    DeviceInfo info;
    const char* id = iio_device_get_id(device);
    const char* name = iio_device_get_name(device);
    const char* label = iio_device_get_label(device);
    info.id = id ? id : "";
    info.name = name ? name : "";
    info.label = label ? label : "";
    if (local) {
        info.bus_address = local_bus_address(info.id);
    }
    info.store_key = board_store_key(info, identity.remote_uri, identity.serial);
    return info;
}

class IioContext : public DeviceContext {
  public:
    IioContext(ContextPtr context, bool local, ContextIdentity identity)
        : context_(std::move(context)), local_(local), identity_(std::move(identity)) {}

    std::vector<DeviceInfo> accelerometers() override {
        std::vector<DeviceInfo> out;
        const unsigned int n = iio_context_get_devices_count(context_.get());
        for (unsigned int i = 0; i < n; ++i) {
            iio_device* device = iio_context_get_device(context_.get(), i);
            if (!iio_device_is_trigger(device) && accel_channels(device)) {
                out.push_back(describe(device, local_, identity_));
            }
        }
        return out;
    }

    Result<std::unique_ptr<AccelDevice>> open(std::string_view selector) override {
        iio_device* device = nullptr;
        if (selector.empty()) {
            const std::vector<DeviceInfo> found = accelerometers();
            if (found.size() != 1) {
                return make_error(
                    ErrorKind::usage,
                    fmt::format("{} accelerometers found; choose one with -d", found.size()));
            }
            device = iio_context_find_device(context_.get(), found.front().id.c_str());
        } else {
            // libiio takes the first device whose id, name or label matches; two parts of
            // one model share a name, and calibrating the wrong one is worse than asking.
            std::vector<std::string> matching;
            for (const DeviceInfo& d : accelerometers()) {
                if (d.id == selector || d.name == selector || d.label == selector) {
                    matching.push_back(d.id);
                }
            }
            if (matching.size() > 1) {
                return make_error(
                    ErrorKind::usage,
                    fmt::format("-d {} matches {} devices ({}): choose one by id "
                                "or label",
                                selector, matching.size(), fmt::join(matching, ", ")));
            }
            device = iio_context_find_device(context_.get(), std::string(selector).c_str());
        }
        if (device == nullptr) {
            return make_error(ErrorKind::usage,
                              fmt::format("no IIO device with id, name or label \"{}\"", selector));
        }
        const auto channels = accel_channels(device);
        if (!channels) {
            return make_error(ErrorKind::usage,
                              fmt::format("\"{}\" has no accel_x/y/z channels", selector));
        }
        return std::unique_ptr<AccelDevice>(std::make_unique<IioAccelDevice>(
            context_, device, *channels, describe(device, local_, identity_), local_));
    }

  private:
    ContextPtr context_;
    bool local_;
    ContextIdentity identity_;
};

}  // namespace

Result<std::unique_ptr<DeviceContext>> open_iio_context(const std::string& uri,
                                                        const std::string& serial) {
    iio_context* raw_context = iio_create_context_from_uri(uri.c_str());
    if (raw_context == nullptr) {
        return device_error(fmt::format("opening IIO context \"{}\"", uri), errno);
    }
    ContextPtr context(raw_context, ContextDeleter{});
    const bool local = uri.rfind("local:", 0) == 0;
    // A board reached over a transport (iiod, USB, serial) joins its key to the URI; an
    // xml: context is a description, not a board elsewhere, and keeps the device's key.
    ContextIdentity identity;
    for (const char* transport : {"ip:", "usb:", "serial:"}) {
        if (uri.rfind(transport, 0) == 0) {
            identity = {uri, serial};
        }
    }
    return std::unique_ptr<DeviceContext>(
        std::make_unique<IioContext>(std::move(context), local, std::move(identity)));
}

}  // namespace accelcal
