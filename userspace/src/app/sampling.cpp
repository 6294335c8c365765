#include "app/sampling.hpp"

#include <deque>

#include <fmt/format.h>

namespace accelcal {

namespace {

Vec3 to_g(const Triple& counts, int counts_per_g) {
    return {static_cast<double>(counts[0]) / counts_per_g,
            static_cast<double>(counts[1]) / counts_per_g,
            static_cast<double>(counts[2]) / counts_per_g};
}

StillnessConfig stillness_config(const SamplingContext& ctx) {
    StillnessConfig config;
    config.quantum_g = 1.0 / ctx.counts_per_g;
    config.max_noise_g = ctx.max_noise_g;
    return config;
}

}  // namespace

Result<SampleStats> measure(const SamplingContext& ctx, std::size_t count, std::string_view what,
                            SampleStats already) {
    if (already.count() >= count) {
        return already;
    }
    SampleStats total = already;
    const std::size_t wanted = count - already.count();
    SampleStats window;
    StillnessJudge judge(stillness_config(ctx));
    std::optional<std::string> moved;
    const auto deadline = std::chrono::steady_clock::now() + ctx.timeout;
    auto sink = [&](const Triple& counts) -> Result<void> {
        if (ctx.cancel.cancelled()) {
            return make_error(ErrorKind::procedure, "interrupted");
        }
        if (std::chrono::steady_clock::now() > deadline) {
            return make_error(ErrorKind::procedure, fmt::format("timed out while {}", what));
        }
        const Vec3 g = to_g(counts, ctx.counts_per_g);
        total.add(g);
        window.add(g);
        if (window.count() == ctx.window_samples) {
            // Only a change between windows is motion here; the first windows settle the judge.
            StillnessVerdict verdict = judge.add_window(window.window());
            if (!verdict.still && verdict.reason.rfind("settling", 0) != 0) {
                return make_error(
                    ErrorKind::procedure,
                    fmt::format("the board is not still while {}: {}", what, verdict.reason));
            }
            window = SampleStats{};
        }
        if (total.count() % 16 == 0 || total.count() == count) {
            ctx.feedback.progress(what, total.count(), count);
        }
        return success();
    };
    auto sampled = ctx.device.sample(wanted, sink);
    if (ctx.samples_taken != nullptr) {
        *ctx.samples_taken += total.count() - already.count();
    }
    if (!sampled) {
        return sampled.error();
    }
    return total;
}

Result<StillPose> wait_until_still(const SamplingContext& ctx, const PoseFilter& accept) {
    const StillnessConfig config = stillness_config(ctx);
    StillnessJudge judge(config);
    const auto deadline = std::chrono::steady_clock::now() + ctx.timeout;
    std::string last_reason;
    std::deque<SampleStats> recent;
    while (true) {
        if (ctx.cancel.cancelled()) {
            return make_error(ErrorKind::procedure, "interrupted");
        }
        if (std::chrono::steady_clock::now() > deadline) {
            return make_error(ErrorKind::procedure,
                              fmt::format("timed out after {} s waiting for the board: {}",
                                          ctx.timeout.count() / 1000, last_reason));
        }
        SampleStats window;
        auto sink = [&](const Triple& counts) -> Result<void> {
            if (ctx.cancel.cancelled()) {
                return make_error(ErrorKind::procedure, "interrupted");
            }
            window.add(to_g(counts, ctx.counts_per_g));
            return success();
        };
        auto sampled = ctx.device.sample(ctx.window_samples, sink);
        if (ctx.samples_taken != nullptr) {
            *ctx.samples_taken += window.count();
        }
        if (!sampled) {
            return sampled.error();
        }
        const StillnessVerdict verdict = judge.add_window(window.window());
        recent.push_back(window);
        while (recent.size() > config.windows) {
            recent.pop_front();
        }
        std::string reason = verdict.reason;
        if (verdict.still) {
            StillPose pose;
            pose.mean_g = window.mean();
            pose.noise_g = judge.noise_floor_g().value_or(window.max_stddev());
            pose.face = detect_face(pose.mean_g);
            for (const SampleStats& agreed : recent) {
                pose.settled.merge(agreed);
            }
            reason = accept(pose);
            if (reason.empty()) {
                return pose;
            }
        }
        if (reason != last_reason) {
            ctx.feedback.status(fmt::format("waiting for the board: {}", reason));
            last_reason = reason;
        }
    }
}

}  // namespace accelcal
