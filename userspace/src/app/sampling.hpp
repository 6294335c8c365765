// Measuring on a device: averaging, waiting for stillness, and the face check.
#pragma once

#include <chrono>
#include <optional>

#include "accelcal/stats.hpp"
#include "accelcal/stillness.hpp"
#include "app/cancel.hpp"
#include "app/clock.hpp"
#include "app/feedback.hpp"
#include "device/device.hpp"

namespace accelcal {

// The samples a procedure took, for its device time. `waiting` is the part of them taken
// before the board lay still in a pose the procedure accepts: time an operator spends
// turning the board, which no measurement can shorten.
struct SampleCounts {
    std::size_t taken = 0;
    std::size_t waiting = 0;
};

struct SamplingContext {
    AccelDevice& device;
    Feedback& feedback;
    const CancelToken& cancel;
    int counts_per_g;
    double max_noise_g;
    std::chrono::milliseconds timeout;
    std::size_t window_samples;
    SampleCounts* counts = nullptr;
    Clock clock = wall_clock;
};

// Averages until `count` samples are in, counting those `already` holds; fails if the board
// moves meanwhile (judged window by window).
Result<SampleStats> measure(const SamplingContext& ctx, std::size_t count, std::string_view what,
                            SampleStats already = {});

struct StillPose {
    Vec3 mean_g{};
    double noise_g = 0.0;  // the measured noise floor, per sample
    std::optional<Face> face;
    // The windows that agreed: samples of the board at rest, good for its average.
    SampleStats settled;
};

// Waits until the board is still and `accept` says yes to its pose; shows what it waits for
// and the time left, at most twice a second.
// `accept` returns an empty string to accept, or what it is waiting for instead.
using PoseFilter = std::function<std::string(const StillPose&)>;
Result<StillPose> wait_until_still(const SamplingContext& ctx, const PoseFilter& accept);

}  // namespace accelcal
