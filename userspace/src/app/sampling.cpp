#include "app/sampling.hpp"

#include <algorithm>
#include <deque>
#include <optional>
#include <string>

#include <fmt/format.h>

namespace accelcal {

namespace {

Vec3 to_g(const Triple& counts, int counts_per_g) {
    return {static_cast<double>(counts[0]) / counts_per_g,
            static_cast<double>(counts[1]) / counts_per_g,
            static_cast<double>(counts[2]) / counts_per_g};
}

// Shows what the wait is for: a new kind of reason at most twice a second, the same one
// again every few seconds so the time left stays current. The numbers in a reason change
// with every window (a dozen a second at 800 Hz) and are not news by themselves.
class WaitMessages {
  public:
    static constexpr std::chrono::milliseconds min_interval{500};
    static constexpr std::chrono::milliseconds repeat_interval{5000};

    WaitMessages(Feedback& feedback, std::chrono::steady_clock::time_point deadline)
        : feedback_(feedback), deadline_(deadline) {}

    void show(std::string_view waiting_for, const std::string& reason,
              std::chrono::steady_clock::time_point now) {
        const std::string kind = reason.substr(0, reason.find(':'));
        if (last_shown_) {
            const auto since = now - *last_shown_;
            if (since < min_interval || (kind == last_kind_ && since < repeat_interval)) {
                return;
            }
        }
        const auto left = std::chrono::ceil<std::chrono::seconds>(deadline_ - now);
        feedback_.status(fmt::format("waiting for {} ({} s left): {}", waiting_for,
                                     std::max<long long>(0, left.count()), reason));
        last_shown_ = now;
        last_kind_ = kind;
    }

  private:
    Feedback& feedback_;
    std::chrono::steady_clock::time_point deadline_;
    std::optional<std::chrono::steady_clock::time_point> last_shown_;
    std::string last_kind_;
};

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
        // Still said, so that a station reading the output sees every measurement end.
        ctx.feedback.progress(what, already.count(), already.count());
        return already;
    }
    SampleStats total = already;
    const std::size_t wanted = count - already.count();
    SampleStats window;
    StillnessJudge judge(stillness_config(ctx));
    std::optional<std::string> moved;
    const auto deadline = ctx.clock() + ctx.timeout;
    auto sink = [&](const Triple& counts) -> Result<void> {
        if (ctx.cancel.cancelled()) {
            return make_error(ErrorKind::procedure, "interrupted");
        }
        if (ctx.clock() > deadline) {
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
    if (ctx.counts != nullptr) {
        ctx.counts->taken += total.count() - already.count();
    }
    if (!sampled) {
        return sampled.error();
    }
    return total;
}

Result<StillPose> wait_until_still(const SamplingContext& ctx, const PoseFilter& accept) {
    const StillnessConfig config = stillness_config(ctx);
    StillnessJudge judge(config);
    const auto deadline = ctx.clock() + ctx.timeout;
    WaitMessages messages(ctx.feedback, deadline);
    std::string last_reason;
    std::string_view waiting_for;
    std::deque<SampleStats> recent;
    std::size_t samples_seen = 0;
    while (true) {
        if (ctx.cancel.cancelled()) {
            return make_error(ErrorKind::procedure, "interrupted");
        }
        if (ctx.clock() > deadline) {
            return make_error(ErrorKind::procedure,
                              fmt::format("timed out after {} s waiting for {}: {}",
                                          ctx.timeout.count() / 1000, waiting_for, last_reason));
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
        samples_seen += window.count();
        if (ctx.counts != nullptr) {
            ctx.counts->taken += window.count();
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
        waiting_for = "the board to be still";
        if (verdict.still) {
            waiting_for = "the board";
            StillPose pose;
            pose.mean_g = window.mean();
            pose.noise_g = judge.noise_floor_g().value_or(window.max_stddev());
            pose.face = detect_face(pose.mean_g);
            for (const SampleStats& agreed : recent) {
                pose.settled.merge(agreed);
            }
            reason = accept(pose);
            if (reason.empty()) {
                if (ctx.counts != nullptr) {
                    ctx.counts->waiting += samples_seen - pose.settled.count();
                }
                return pose;
            }
        }
        messages.show(waiting_for, reason, ctx.clock());
        last_reason = reason;
    }
}

}  // namespace accelcal
