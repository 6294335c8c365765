// The calibration procedures, on any AccelDevice: flat, six-position (operator and fixture
// modes), zero and verify. Each one leaves the device's settings as found, and its calibbias
// as found unless it completes and passes.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "accelcal/limits.hpp"
#include "accelcal/record.hpp"
#include "accelcal/store_format.hpp"
#include "app/cancel.hpp"
#include "app/clock.hpp"
#include "app/feedback.hpp"
#include "device/device.hpp"

namespace accelcal {

enum class SixMethod { mean_of_zero_g_faces, midpoint };

struct ProcedureOptions {
    Limits limits;
    std::optional<std::size_t> samples;  // per measurement; default from the measured noise
    std::optional<double> odr;           // default: the fastest rate the device has
    Face face{Axis::z, +1};
    std::chrono::milliseconds timeout{60000};
    SixMethod six_method = SixMethod::midpoint;
    std::string serial;
    // verify: the sensitivities a six-position calibration saved, so the vertical axis is
    // judged against what it should read (s x 1 g), not against 1 g.
    std::optional<Vec3> saved_sensitivity;
    std::string tool_version;
    std::string timestamp;
    // The default N keeps noise under this at `noise_sigmas` sigma.
    double noise_target_g = 0.0002;
    double noise_sigmas = 3.0;
    std::size_t max_samples = 20000;
    // What the output's rounding asks for on top of the noise (the 10-bit part's 3.9 mg
    // count) is held to this much device time per pose; AN4069 waits 1.3 s.
    std::chrono::milliseconds pose_budget{1200};
};

struct ProcedureEnv {
    AccelDevice& device;
    Feedback& feedback;
    const CancelToken& cancel;
    Clock clock = wall_clock;
};

// Called with the finished, passing record before the new calibbias is committed; an error
// here rolls the registers back.
using Persist = std::function<Result<void>(const CalibrationRecord&)>;

Result<CalibrationRecord> run_flat(const ProcedureEnv& env, const ProcedureOptions& options,
                                   const Persist& persist);
Result<CalibrationRecord> run_zero(const ProcedureEnv& env, const ProcedureOptions& options,
                                   const Persist& persist);
Result<CalibrationRecord> run_verify(const ProcedureEnv& env, const ProcedureOptions& options);
Result<CalibrationRecord> run_six_operator(const ProcedureEnv& env, const ProcedureOptions& options,
                                           const Persist& persist);

struct FixtureStep {
    CalibrationRecord record;
    SixPositionState state;  // to keep for the next call, unless complete
    bool complete = false;
};

Result<FixtureStep> run_six_fixture(const ProcedureEnv& env, const ProcedureOptions& options,
                                    Face face, std::optional<SixPositionState> state,
                                    const Persist& persist);

// flat --flip, operator mode: pose 1, then `turned` waits for the operator to say the
// board is turned (an error when the input ends or the run is interrupted), then pose 2.
using AwaitOperator = std::function<Result<void>()>;
Result<CalibrationRecord> run_flat_flip(const ProcedureEnv& env, const ProcedureOptions& options,
                                        const Persist& persist, const AwaitOperator& turned);

// flat --flip --pose 1|2, fixture mode: pose 1 is kept in a state (the slot of its face),
// pose 2 finishes from it; `state` is what the store holds for this board, if anything.
Result<FixtureStep> run_flat_flip_pose(const ProcedureEnv& env, const ProcedureOptions& options,
                                       int pose, std::optional<SixPositionState> state,
                                       const Persist& persist);

}  // namespace accelcal
