#include "app/procedures.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "accelcal/conversions.hpp"
#include "accelcal/flip.hpp"
#include "accelcal/offset_estimate.hpp"
#include "accelcal/solvers.hpp"
#include "app/safety.hpp"
#include "app/sampling.hpp"

namespace accelcal {

namespace {

// Refine when the residual exceeds half a register LSB.
constexpr double refine_threshold_g = 0.5 / off_lsb_per_g;

double max_abs(const Vec3& v) {
    return std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
}

// The largest of the axes other than the face's: what flat takes as offset from a table.
double horizontal_of(const Vec3& v, const Face& face) {
    double out = 0.0;
    for (Axis axis : all_axes) {
        if (axis != face.axis) {
            out = std::max(out, std::fabs(v[index(axis)]));
        }
    }
    return out;
}

std::string face_list(const std::vector<Face>& faces) {
    std::string out;
    for (const Face& f : faces) {
        out += (out.empty() ? "" : " ") + f.name();
    }
    return out;
}

// One procedure's hold on the device: the guards, and the best-resolving configuration.
class Session {
  public:
    static Result<Session> begin(const ProcedureEnv& env, const ProcedureOptions& options) {
        auto settings = SettingsGuard::capture(env.device);
        if (!settings) {
            return settings.error();
        }
        auto calibbias = CalibbiasGuard::capture(env.device);
        if (!calibbias) {
            return calibbias.error();
        }
        Session session(env, options, std::move(settings).value(), std::move(calibbias).value());
        if (auto configured = session.configure(); !configured) {
            return session.fail(configured.error());
        }
        return session;
    }

    Session(Session&&) = default;

    SamplingContext sampling() const {
        return SamplingContext{env_.device,
                               env_.feedback,
                               env_.cancel,
                               counts_per_g_,
                               options_.limits.max_noise_mg * 1e-3,
                               options_.timeout,
                               window_samples_,
                               counts_.get(),
                               env_.clock};
    }
    int counts_per_g() const { return counts_per_g_; }
    const Triple& as_found() const { return calibbias_.as_found(); }
    std::vector<std::string>& notes() { return notes_; }

    std::size_t samples_for(double noise_g) const {
        if (options_.samples) {
            return *options_.samples;
        }
        // A part over its noise limit fails whatever the average says: no point in the
        // minutes of samples its noise would ask for.
        if (noise_g > options_.limits.max_noise_mg * 1e-3) {
            return 2 * window_samples_;
        }
        // At 800 Hz with LNOISE a sample's noise is 99 ug/sqrt(Hz) x sqrt(400 Hz) = 1.98 mg.
        // The 10-bit part's 3.9 mg count adds a twelfth of a count squared, 1.27 mg^2 to the
        // noise's 3.92: the noise dithers it (1.98 mg is half a count), so each sample's
        // rounding is independent of the last and does average out, but as variance the
        // 0.2 mg target pays for: 1.32 times the 12-bit part's samples, 1.46 s. A lower rate
        // with more oversampling would not help: less noise per sample, fewer samples, and
        // under half a count the dither stops and the mean sticks to a count (up to 3.9 mg
        // off) however long it averages. So the fastest rate stays, and what the rounding
        // alone asks for on top of the noise is held to the budget: 960 samples, 3 sigma of
        // 0.221 mg instead of 0.200 on a typical 8453, which the rounding to 1.953 mg
        // registers feels only when the offset sits within 0.021 mg of a rounding edge. 1.2 s
        // keeps six's mean per face, the check after the write shared out, under the note's
        // 1.3 s; the sixth fixture call, which takes that check, is about 1.45 s alone. A
        // part whose own noise asks for more still gets it.
        const auto sized = [&](double sigma_g) {
            return samples_for_noise(sigma_g, options_.noise_target_g, options_.noise_sigmas,
                                     2 * window_samples_, options_.max_samples);
        };
        const double quantum_g = 1.0 / counts_per_g_;
        const double rounding_variance = quantum_g * quantum_g / 12.0;
        const double own_noise_g = std::sqrt(std::max(0.0, noise_g * noise_g - rounding_variance));
        const auto budget = static_cast<std::size_t>(
            odr_hz_ * std::chrono::duration<double>(options_.pose_budget).count());
        return std::min(sized(noise_g), std::max(budget, sized(own_noise_g)));
    }

    // The check after a write need only resolve a quarter of a register LSB.
    std::size_t check_samples_for(double noise_g, std::size_t full) const {
        return samples_for_noise(noise_g, 0.25 / off_lsb_per_g, options_.noise_sigmas,
                                 window_samples_, std::max(full, window_samples_));
    }

    Result<void> write(const Triple& lsb) { return calibbias_.write(lsb); }

    // Writes the registers that null `as_found_offset_g`, an offset measured with the
    // as-found registers in, and returns them.
    Result<Triple> write_nulling(const Vec3& as_found_offset_g) {
        auto target = registers_nulling(as_found_offset_g, as_found());
        if (!target) {
            return target.error();
        }
        if (auto written = write(*target); !written) {
            return written.error();
        }
        return target;
    }

    // Restores everything the procedure changed and returns `error` with how that went.
    Error fail(Error error) {
        Error out = std::move(error);
        auto rolled_back = calibbias_.rollback();
        if (calibbias_.rewrote() || !rolled_back) {
            out = with_cleanup(std::move(out), rolled_back, "restoring the as-found calibbias");
        } else {
            out.message += "; no register was written";
        }
        return with_cleanup(std::move(out), settings_.restore(), "restoring the device settings");
    }

    // Keeps the new calibbias, puts the settings back.
    Result<void> complete() {
        calibbias_.commit();
        return settings_.restore();
    }

    // Limits failed: as-found calibbias back, settings back, no error.
    Result<void> abandon() {
        if (auto r = calibbias_.rollback(); !r) {
            return r;
        }
        return settings_.restore();
    }

    // The notes so far, and how the samples were taken.
    std::vector<std::string> final_notes() const {
        std::vector<std::string> out = notes_;
        out.push_back(fmt::format("{} samples at {} Hz: {:.2f} s of device time", counts_->taken,
                                  odr_hz_, device_time_s()));
        if (env_.device.sampling_path() == SamplingPath::buffer) {
            out.push_back("sampled through the IIO buffer");
        } else {
            out.push_back("sampled by raw reads: " + env_.device.sampling_note());
        }
        return out;
    }

    double device_time_s() const { return seconds(counts_->taken); }
    double waiting_time_s() const { return seconds(counts_->waiting); }

    // Every record leaves with the notes and how long the device was sampled.
    void account(CalibrationRecord& record) const {
        record.notes = final_notes();
        record.device_time_s = device_time_s();
        record.waiting_time_s = waiting_time_s();
    }

    CalibrationRecord new_record(const std::string& procedure) const {
        CalibrationRecord record;
        record.procedure = procedure;
        record.tool_version = options_.tool_version;
        record.timestamp = options_.timestamp;
        record.serial = options_.serial;
        record.device = env_.device.info();
        record.counts_per_g = counts_per_g_;
        record.as_found_lsb = calibbias_.as_found();
        return record;
    }

  private:
    double seconds(std::size_t samples) const {
        return odr_hz_ > 0 ? static_cast<double>(samples) / odr_hz_ : 0.0;
    }

    Session(const ProcedureEnv& env, const ProcedureOptions& options, SettingsGuard settings,
            CalibbiasGuard calibbias)
        : env_(env),
          options_(options),
          settings_(std::move(settings)),
          calibbias_(std::move(calibbias)) {}

    Result<void> configure() {
        AccelDevice& device = env_.device;
        auto scales = device.scale_available();
        if (!scales) {
            return scales.error();
        }
        auto finest = finest_scale(*scales);
        if (!finest) {
            return finest.error();
        }
        if (auto r = device.set_scale(*finest); !r) {
            return r;
        }
        auto scale = device.scale();
        if (!scale) {
            return scale.error();
        }
        auto cpg = counts_per_g_from_scale(*scale);
        if (!cpg) {
            return cpg.error();
        }
        counts_per_g_ = *cpg;
        auto rates = device.sampling_frequency_available();
        if (!rates) {
            return rates.error();
        }
        // The noise of a mean over a fixed time is the same at every ODR (the oversampling
        // ratio makes up for it), but the fastest ODR needs no oversampling mode to get
        // there, which a driver may not set right, and dithers the 10-bit part best.
        std::optional<double> odr = options_.odr;
        if (!odr && !rates->empty()) {
            odr = *std::max_element(rates->begin(), rates->end());
        }
        if (odr) {
            if (std::none_of(rates->begin(), rates->end(),
                             [&](double r) { return std::fabs(r - *odr) < 1e-6; })) {
                return make_error(ErrorKind::usage,
                                  fmt::format("--odr {} is not one the device offers", *odr));
            }
            if (auto r = device.set_sampling_frequency(*odr); !r) {
                return r;
            }
        }
        if (device.has_oversampling()) {
            // The highest ratio is the high-resolution mode: least noise per sample.
            auto ratios = device.oversampling_ratio_available();
            if (ratios && !ratios->empty()) {
                if (auto r = device.set_oversampling_ratio(
                        *std::max_element(ratios->begin(), ratios->end()));
                    !r) {
                    return r;
                }
            }
        }
        if (device.has_low_noise()) {
            // LNOISE lowers the noise density (99 against 126 ug/sqrt(Hz), typical) and
            // is valid at the 2 g the procedure measures in.
            if (auto r = device.set_low_noise(true); !r) {
                return r;
            }
        }
        auto rate = device.sampling_frequency();
        if (!rate) {
            return rate.error();
        }
        odr_hz_ = *rate;
        window_samples_ = std::clamp<std::size_t>(static_cast<std::size_t>(*rate / 4.0), 8, 64);
        return success();
    }

    ProcedureEnv env_;
    ProcedureOptions options_;
    SettingsGuard settings_;
    CalibbiasGuard calibbias_;
    int counts_per_g_ = 0;
    double odr_hz_ = 0.0;
    std::size_t window_samples_ = 16;
    // On the heap so the count survives the Session's moves.
    std::unique_ptr<SampleCounts> counts_ = std::make_unique<SampleCounts>();
    std::vector<std::string> notes_;
};

PoseFilter any_still_pose() {
    return [](const StillPose&) { return std::string{}; };
}

FaceAverage face_average(const Face& face, const SampleStats& stats) {
    return FaceAverage{face.name(), stats.mean(), stats.stddev(), stats.count()};
}

void note_quantisation(Session& session, double noise_g) {
    if (noise_g < 0.5 / session.counts_per_g()) {
        session.notes().push_back(fmt::format(
            "noise {:.3f} mg is under half a count ({:.3f} mg): averages resolve only to a count",
            noise_g * 1e3, 0.5e3 / session.counts_per_g()));
    }
}

// The checks a record failed, with their values, as its failure.
std::string failed_checks(const std::vector<LimitCheck>& checks) {
    std::string out = "limits failed:";
    for (const LimitCheck& c : checks) {
        if (!c.pass) {
            out += fmt::format(" {} {:.3f} over {:.3f}", c.name, c.value, c.limit);
        }
    }
    return out;
}

// Judges a finished record against its checks: a pass is saved and kept, a
// failure puts the as-found calibbias back and is reported, not raised.
Result<CalibrationRecord> conclude(Session& session, const Persist& persist,
                                   CalibrationRecord record) {
    record.pass = all_pass(record.checks);
    session.account(record);
    if (!record.pass) {
        if (record.failure.empty()) {
            record.failure = failed_checks(record.checks);
        }
        record.notes.push_back("limits failed: the as-found calibbias is restored");
        if (auto r = session.abandon(); !r) {
            return r.error();
        }
        return record;
    }
    if (auto saved = persist(record); !saved) {
        return session.fail(saved.error());
    }
    if (auto done = session.complete(); !done) {
        return done.error();
    }
    return record;
}

// A fixture call that keeps what it measured for a later one and writes nothing: only the
// noise can fail it.
Result<CalibrationRecord> conclude_kept_step(Session& session, const Limits& limits,
                                             CalibrationRecord record, std::string note) {
    session.account(record);
    record.notes.push_back(std::move(note));
    record.checks =
        check_limits(Measurements{{}, record.noise_g, std::nullopt, std::nullopt}, limits);
    record.pass = all_pass(record.checks);
    if (!record.pass) {
        record.failure = failed_checks(record.checks);
    }
    if (auto done = session.complete(); !done) {
        return done.error();
    }
    return record;
}

// How the reading after a write is checked against what the registers should give.
struct WriteCheck {
    const SamplingContext& ctx;
    Face face;
    // What the face reads apart from its offset; none for the flat method, which takes 1 g.
    std::optional<Vec3> expected_g;
    double noise_g;
    std::size_t samples;       // the short check
    std::size_t full_samples;  // a re-measurement when the short check does not fit
    // Still samples already taken after the write, which the short check counts.
    SampleStats settled{};
};

Vec3 offset_on_face(const WriteCheck& check, const SampleStats& stats) {
    return check.expected_g ? stats.mean() - *check.expected_g
                            : flat_offset(stats.mean(), check.face);
}

// Measures with `registers` written and adds the result to `estimate`. A short check that
// does not fit the estimate is repeated in full; if that does not fit either, the board
// moved or the part's OFF does not act as 1/512 g per LSB, and nothing can be trusted.
Result<SampleStats> check_write(const WriteCheck& check, const Triple& registers,
                                OffsetEstimate& estimate, std::vector<std::string>& notes) {
    const double quantum_g = 1.0 / check.ctx.counts_per_g;
    auto after =
        measure(check.ctx, check.samples,
                fmt::format("checking the write on face {}", check.face.name()), check.settled);
    if (!after) {
        return after.error();
    }
    Agreement fit = estimate.agreement(offset_on_face(check, *after), registers, after->count(),
                                       check.noise_g, quantum_g);
    if (!fit.agrees && check.full_samples > after->count()) {
        notes.push_back(
            fmt::format("the check after the write was {:.3f} mg from the prediction "
                        "(noise explains {:.3f} mg): measured again in full",
                        max_abs(fit.difference_g) * 1e3, fit.tolerance_g * 1e3));
        after = measure(check.ctx, check.full_samples, "measuring again after the write");
        if (!after) {
            return after.error();
        }
        fit = estimate.agreement(offset_on_face(check, *after), registers, after->count(),
                                 check.noise_g, quantum_g);
    }
    if (!fit.agrees) {
        return make_error(
            ErrorKind::procedure,
            fmt::format("after the write the offset is {:.3f} mg from what the registers should "
                        "give (noise explains {:.3f} mg): the board moved, or the part's offset "
                        "registers do not add 1/512 g per LSB",
                        max_abs(fit.difference_g) * 1e3, fit.tolerance_g * 1e3));
    }
    estimate.absorb(offset_on_face(check, *after), registers, after->count());
    return after;
}

// What a board must pass before anything is written, checked on what was measured: the
// limits, and whether the registers can hold `correction_g` (unless `reach_is_defect` is
// false). Noise over the limit reaches here only when it was white, the part's own (the
// stillness judge refuses a vibration), so it is the part's defect as much as an offset
// beyond the register is. Returns the reason for a defect, and fills `checks` either way.
std::optional<std::string> defect_before_write(const Measurements& measured,
                                               const Vec3& correction_g, bool reach_is_defect,
                                               const Limits& limits,
                                               std::vector<LimitCheck>& checks) {
    checks = check_limits(measured, limits);
    std::optional<std::string> defect;
    if (reach_is_defect) {
        checks.push_back(register_reach_check(correction_g));
        if (auto fits = off_lsb_for_corrections(correction_g); !fits) {
            defect = fits.error().message;
        }
    }
    const double noise_g = max_abs(measured.noise_g);
    if (!defect && noise_g > limits.max_noise_mg * 1e-3) {
        defect = fmt::format(
            "noise {:.2f} mg over the limit {:.2f} mg on a still board, white as a part's own "
            "noise is: the part is too noisy to calibrate, unless the station shakes it",
            noise_g * 1e3, limits.max_noise_mg);
    }
    return defect;
}

enum class FlatKind { flat, zero };

Result<CalibrationRecord> run_flat_kind(const ProcedureEnv& env, const ProcedureOptions& options,
                                        const Persist& persist, FlatKind kind) {
    auto begun = Session::begin(env, options);
    if (!begun) {
        return begun.error();
    }
    Session& session = *begun;
    const SamplingContext ctx = session.sampling();
    env.feedback.status(kind == FlatKind::flat
                            ? fmt::format("lay the board flat with {} up", options.face.name())
                            : "hold the board in the pose that becomes zero");
    auto pose = wait_until_still(ctx, any_still_pose());
    if (!pose) {
        return session.fail(pose.error());
    }
    Face face = options.face;
    // The axis nearest vertical is the face up, however large the offsets: a pose that needs
    // more than the register holds is refused further on, with the axis and the value.
    const std::optional<Face> up = dominant_face(pose->mean_g);
    if (kind == FlatKind::flat) {
        if (!up || *up != face) {
            return session.fail(
                make_error(ErrorKind::procedure,
                           fmt::format("wrong face: {} is up, expected {}",
                                       up ? up->name() : std::string("no face"), face.name())));
        }
    } else {
        // The axis nearest vertical keeps its 1 g; everything else the pose shows is offset.
        face = up.value_or(Face{Axis::z, +1});
        session.notes().push_back(fmt::format("zero pose is {:.1f} degrees from {}",
                                              tilt_from_face_deg(pose->mean_g, face), face.name()));
    }
    note_quantisation(session, pose->noise_g);
    const std::size_t samples = session.samples_for(pose->noise_g);
    const std::size_t check_samples = session.check_samples_for(pose->noise_g, samples);
    // The estimate gets `samples` in all: the still windows, the as-found average, and the
    // check after the write.
    auto as_found = measure(ctx, samples - std::min(samples, check_samples),
                            "averaging the as-found offset", pose->settled);
    if (!as_found) {
        return session.fail(as_found.error());
    }
    CalibrationRecord record = session.new_record(kind == FlatKind::flat ? "flat" : "zero");
    record.samples_per_face = samples;
    record.faces.push_back(face_average(face, *as_found));
    record.noise_g = as_found->stddev();
    record.as_found_offset_g = flat_offset(as_found->mean(), face);
    record.part_offset_g = remove_register_offset(record.as_found_offset_g, session.as_found());
    if (kind == FlatKind::flat) {
        record.flat_face = face;
    }
    // A zero pose past the register is the pose's fault, not the board's: refused (exit 4),
    // as the offset limit does not apply to it either.
    if (auto defect =
            defect_before_write(Measurements{kind == FlatKind::flat ? record.part_offset_g : Vec3{},
                                             record.noise_g, std::nullopt, std::nullopt},
                                correction_nulling(record.as_found_offset_g, session.as_found()),
                                kind == FlatKind::flat, options.limits, record.checks)) {
        record.failure = *defect;
        if (!pose->face) {
            // One pose cannot tell a lean from an offset; the operator can.
            record.failure += fmt::format(
                "; no offset the register holds and no lean under {:.0f} degrees reads like "
                "this: is the board level with {} up?",
                FaceDetectConfig{}.max_tilt_deg, face.name());
        }
        return conclude(session, persist, std::move(record));
    }
    record.checks.clear();

    auto target = session.write_nulling(record.as_found_offset_g);
    if (!target) {
        return session.fail(target.error());
    }
    OffsetEstimate estimate(record.as_found_offset_g, session.as_found(), as_found->count());
    const WriteCheck check{ctx, face, std::nullopt, pose->noise_g, check_samples, samples};
    bool refined = false;
    Vec3 residual{};
    while (true) {
        auto after = check_write(check, *target, estimate, session.notes());
        if (!after) {
            return session.fail(after.error());
        }
        record.faces.push_back(face_average(face, *after));
        record.faces.back().face += refined ? " (after the refinement)" : " (after the write)";
        residual = estimate.residual_with(*target);
        if (refined || max_abs(residual) <= refine_threshold_g) {
            break;
        }
        auto better = registers_nulling(residual, *target);
        if (!better) {
            // A part at the register's very end: its defect as much as a larger offset.
            record.checks = check_limits(
                Measurements{record.part_offset_g, record.noise_g, residual, std::nullopt},
                options.limits);
            record.checks.push_back(register_reach_check(correction_nulling(residual, *target)));
            record.failure = better.error().message;
            return conclude(session, persist, std::move(record));
        }
        if (*better == *target) {
            break;
        }
        session.notes().push_back(fmt::format(
            "refined once: residual {:.3f} mg over half a register LSB", max_abs(residual) * 1e3));
        if (auto written = session.write(*better); !written) {
            return session.fail(written.error());
        }
        target = better;
        refined = true;
    }
    record.as_left_lsb = *target;
    record.residual_g = residual;
    Measurements measured{record.part_offset_g, record.noise_g, residual, std::nullopt};
    if (kind == FlatKind::zero) {
        // A deliberate tilt is not a board defect: the offset limit does not apply.
        measured.offset_g = {0.0, 0.0, 0.0};
    } else {
        measured.horizontal_offset_g = horizontal_of(record.part_offset_g, face);
    }
    record.checks = check_limits(measured, options.limits);
    return conclude(session, persist, std::move(record));
}

// The per-sample noise of the faces measured so far, pooled within each face (the faces'
// means differ by a g), on the noisiest axis; none before the first face.
std::optional<double> pooled_noise_g(const MeasuredFaces& progress) {
    Vec3 weighted_variance{};
    std::size_t degrees_of_freedom = 0;
    for (std::size_t i = 0; i < progress.samples.size(); ++i) {
        if (progress.samples[i] < 2) {
            continue;  // a face not measured yet
        }
        // Each face's deviation is about its own mean: n - 1 degrees of freedom.
        const std::size_t dof = progress.samples[i] - 1;
        for (std::size_t axis = 0; axis < 3; ++axis) {
            const double sigma = progress.noise_g[i][axis];
            weighted_variance[axis] += static_cast<double>(dof) * sigma * sigma;
        }
        degrees_of_freedom += dof;
    }
    if (degrees_of_freedom == 0) {
        return std::nullopt;
    }
    const double worst =
        std::max({weighted_variance[0], weighted_variance[1], weighted_variance[2]});
    return std::sqrt(worst / static_cast<double>(degrees_of_freedom));
}

// The samples a six-position face takes. A few still windows' noise floor is off by a
// tenth either way: it sizes only the first face, and each face after it is sized from the
// noise of every sample measured so far.
std::size_t six_face_samples(const Session& session, const MeasuredFaces& measured,
                             double window_noise_g) {
    return session.samples_for(pooled_noise_g(measured).value_or(window_noise_g));
}

std::vector<Face> remaining_faces(const SixFaceReadings& readings) {
    std::vector<Face> out;
    for (const Face& face : all_faces) {
        if (!readings[face_index(face)]) {
            out.push_back(face);
        }
    }
    return out;
}

// All six faces measured: solve, write, verify on the face the board lies on now.
Result<CalibrationRecord> finish_six(const ProcedureEnv& env, const ProcedureOptions& options,
                                     const Persist& persist, Session& session,
                                     const MeasuredFaces& progress,
                                     std::optional<Face> current_face, CalibrationRecord record) {
    const SamplingContext ctx = session.sampling();
    auto solution = solve_six_position(progress.part_reading_g);
    if (!solution) {
        return session.fail(solution.error());
    }
    record.six = *solution;
    std::vector<Orientation> orientations;
    for (const Face& face : all_faces) {
        orientations.push_back({face.gravity(), *progress.part_reading_g[face_index(face)]});
        for (std::size_t i = 0; i < 3; ++i) {
            record.noise_g[i] = std::max(record.noise_g[i], progress.noise_g[face_index(face)][i]);
        }
    }
    if (auto fit = fit_linear_model(orientations); fit) {
        record.lsq = *fit;
    } else {
        session.notes().push_back("least-squares fit: " + fit.error().message);
    }
    const Vec3 part_offset = options.six_method == SixMethod::midpoint
                                 ? solution->offset_midpoint
                                 : solution->offset_mean_of_zero_g_faces;
    record.part_offset_g = part_offset;
    record.as_found_offset_g = part_offset;
    for (std::size_t i = 0; i < 3; ++i) {
        record.as_found_offset_g[i] += session.as_found()[i] / off_lsb_per_g;
    }
    session.notes().push_back(options.six_method == SixMethod::midpoint
                                  ? "offsets from the midpoint of +1 g and -1 g"
                                  : "offsets from the mean of the four 0 g faces");
    if (auto defect = defect_before_write(
            Measurements{part_offset, record.noise_g, std::nullopt, solution->sensitivity},
            correction_nulling(part_offset, {0, 0, 0}), true, options.limits, record.checks)) {
        record.failure = *defect;
        return conclude(session, persist, std::move(record));
    }
    record.checks.clear();
    auto target = registers_nulling(part_offset, {0, 0, 0});
    if (!target) {
        return session.fail(target.error());
    }
    if (auto written = session.write(*target); !written) {
        return session.fail(written.error());
    }
    // An operator lifts the board after the last face: verification waits for it to lie
    // still on a face again. A fixture still holds the last face.
    Face face = current_face.value_or(Face{Axis::z, +1});
    SampleStats settled;
    if (!current_face) {
        env.feedback.prompt("offsets written; lay the board still on any face to verify");
        auto pose = wait_until_still(ctx, [](const StillPose& p) -> std::string {
            return p.face ? std::string{} : "a face up to verify on";
        });
        if (!pose) {
            return session.fail(pose.error());
        }
        face = *pose->face;
        settled = pose->settled;
    }
    // What the verify face reads apart from the offset comes from that face's own average,
    // not from 1 g times the sensitivity: its horizontal axes also carry cross-axis coupling
    // and the fixture's tilt, which cancel across the six faces but not on one.
    const Vec3 expected = *progress.part_reading_g[face_index(face)] - part_offset;
    const std::size_t samples = record.samples_per_face;
    const double noise_g = std::max({record.noise_g[0], record.noise_g[1], record.noise_g[2]});
    OffsetEstimate estimate(part_offset, {0, 0, 0}, samples);
    // The still windows count, but a window beyond them is taken whatever: the check must
    // see the board where it is now, not only where it came to rest.
    const std::size_t check_samples =
        std::max(session.check_samples_for(noise_g, samples), settled.count() + ctx.window_samples);
    const WriteCheck check{ctx, face, expected, noise_g, check_samples, samples, settled};
    auto after = check_write(check, *target, estimate, session.notes());
    if (!after) {
        return session.fail(after.error());
    }
    if (detect_face(after->mean()) != face) {
        return session.fail(
            make_error(ErrorKind::procedure,
                       fmt::format("the board left face {} while it was verified", face.name())));
    }
    const Vec3 residual = estimate.residual_with(*target);
    record.faces.push_back(face_average(face, *after));
    record.faces.back().face += " (verify)";
    record.as_left_lsb = *target;
    record.residual_g = residual;
    record.checks = check_limits(
        Measurements{part_offset, record.noise_g, residual, solution->sensitivity}, options.limits);
    return conclude(session, persist, std::move(record));
}

// One pose of flat --flip, measured: the part's reading, its noise and sample count.
struct MeasuredPose {
    FlipPose pose;
    SampleStats stats;
    double noise_floor_g = 0.0;
};

// Waits for the board to lie still with the flat face up and averages half of what
// one-pose flat takes: the mean of the two poses then holds as many samples as flat's one.
Result<MeasuredPose> measure_flip_pose(const ProcedureOptions& options, Session& session,
                                       int number) {
    const SamplingContext ctx = session.sampling();
    auto pose = wait_until_still(ctx, any_still_pose());
    if (!pose) {
        return pose.error();
    }
    const std::optional<Face> up = dominant_face(pose->mean_g);
    if (!up || *up != options.face) {
        return make_error(
            ErrorKind::procedure,
            fmt::format("wrong face for pose {}: {} is up, expected {}", number,
                        up ? up->name() : std::string("no face"), options.face.name()));
    }
    note_quantisation(session, pose->noise_g);
    const std::size_t samples = (session.samples_for(pose->noise_g) + 1) / 2;
    auto stats = measure(ctx, samples, fmt::format("averaging pose {}", number), pose->settled);
    if (!stats) {
        return stats.error();
    }
    MeasuredPose out;
    out.pose = FlipPose{*up, remove_register_offset(stats->mean(), session.as_found())};
    out.stats = *stats;
    out.noise_floor_g = pose->noise_g;
    return out;
}

void keep_pose(SixPositionState& state, const MeasuredPose& measured) {
    const std::size_t i = face_index(measured.pose.face);
    state.faces.keep(i, measured.pose.part_reading_g, measured.stats.stddev(),
                     measured.stats.count());
}

// The face whose slot holds the kept pose 1, if any.
std::optional<Face> kept_face(const SixPositionState& state) {
    for (const Face& face : all_faces) {
        if (state.faces.part_reading_g[face_index(face)]) {
            return face;
        }
    }
    return std::nullopt;
}

// Both poses measured, the board in pose 2: solve, write, check on pose 2, conclude.
Result<CalibrationRecord> finish_flip(const ProcedureOptions& options, const Persist& persist,
                                      Session& session, const std::optional<FlipPose>& pose1,
                                      const Vec3& pose1_noise, std::size_t pose1_samples,
                                      const MeasuredPose& pose2, CalibrationRecord record) {
    const SamplingContext ctx = session.sampling();
    auto solution = solve_flip(pose1, pose2.pose);
    if (!solution) {
        return session.fail(solution.error());
    }
    const Face face = pose2.pose.face;
    record.flat_face = face;
    record.flip = *solution;
    record.part_offset_g = solution->part_offset_g;
    record.as_found_offset_g = solution->part_offset_g;
    for (std::size_t i = 0; i < 3; ++i) {
        record.as_found_offset_g[i] += session.as_found()[i] / off_lsb_per_g;
        record.noise_g[i] = std::max(pose1_noise[i], pose2.stats.stddev()[i]);
    }
    const std::size_t samples = pose1_samples + pose2.stats.count();
    session.notes().push_back(fmt::format(
        "offsets from the mean of two poses turned 180 degrees about the vertical: the table's "
        "tilt cancels; cross-axis coupling and {}'s gain error stay in, as in flat",
        axis_letter(face.axis)));
    Measurements measured{record.part_offset_g,
                          record.noise_g,
                          std::nullopt,
                          std::nullopt,
                          horizontal_of(record.part_offset_g, face),
                          solution->tilt_deg};
    if (auto defect = defect_before_write(
            measured, correction_nulling(record.as_found_offset_g, session.as_found()), true,
            options.limits, record.checks)) {
        record.failure = *defect;
        return conclude(session, persist, std::move(record));
    }
    // A table leaning more than the line allows is the station's fault: nothing is written.
    if (solution->tilt_deg > options.limits.max_tilt_deg) {
        record.failure =
            fmt::format("the table leans {:.3f} degrees, over the limit {:.3f}: level the fixture",
                        solution->tilt_deg, options.limits.max_tilt_deg);
        return conclude(session, persist, std::move(record));
    }
    record.checks.clear();
    auto target = session.write_nulling(record.as_found_offset_g);
    if (!target) {
        return session.fail(target.error());
    }
    // Pose 2's reading, tilt and all, is predicted from its own average: only the
    // correction written changes it.
    OffsetEstimate estimate(record.as_found_offset_g, session.as_found(), samples);
    const double noise_g = std::max(pose2.noise_floor_g, max_abs(pose1_noise));
    const WriteCheck check{ctx,
                           face,
                           flip_expected_g(*solution, pose2.pose),
                           noise_g,
                           session.check_samples_for(noise_g, pose2.stats.count()),
                           pose2.stats.count()};
    auto after = check_write(check, *target, estimate, session.notes());
    if (!after) {
        return session.fail(after.error());
    }
    if (dominant_face(after->mean()) != face) {
        return session.fail(make_error(
            ErrorKind::procedure,
            fmt::format("the board left face {} while the write was checked", face.name())));
    }
    record.faces.push_back(face_average(face, *after));
    record.faces.back().face += " pose 2 (after the write)";
    record.as_left_lsb = *target;
    record.residual_g = estimate.residual_with(*target);
    measured.residual_g = record.residual_g;
    record.checks = check_limits(measured, options.limits);
    return conclude(session, persist, std::move(record));
}

}  // namespace

Result<CalibrationRecord> run_flat(const ProcedureEnv& env, const ProcedureOptions& options,
                                   const Persist& persist) {
    return run_flat_kind(env, options, persist, FlatKind::flat);
}

Result<CalibrationRecord> run_zero(const ProcedureEnv& env, const ProcedureOptions& options,
                                   const Persist& persist) {
    return run_flat_kind(env, options, persist, FlatKind::zero);
}

Result<CalibrationRecord> run_verify(const ProcedureEnv& env, const ProcedureOptions& options) {
    auto begun = Session::begin(env, options);
    if (!begun) {
        return begun.error();
    }
    Session& session = *begun;
    const SamplingContext ctx = session.sampling();
    auto pose = wait_until_still(ctx, any_still_pose());
    if (!pose) {
        return session.fail(pose.error());
    }
    if (!pose->face) {
        return session.fail(
            make_error(ErrorKind::procedure, "no face is up: lay the board on a face to verify"));
    }
    const Face face = *pose->face;
    note_quantisation(session, pose->noise_g);
    const std::size_t samples = session.samples_for(pose->noise_g);
    auto stats = measure(ctx, samples, "measuring the residual", pose->settled);
    if (!stats) {
        return session.fail(stats.error());
    }
    CalibrationRecord record = session.new_record("verify");
    record.samples_per_face = samples;
    record.faces.push_back(face_average(face, *stats));
    record.noise_g = stats->stddev();
    record.as_found_offset_g = flat_offset(stats->mean(), face);
    record.residual_g = record.as_found_offset_g;
    if (options.saved_sensitivity) {
        // After six positions the vertical axis reads s x 1 g, not 1 g: judge it on that.
        const std::size_t up = index(face.axis);
        const double sensitivity = (*options.saved_sensitivity)[up];
        (*record.residual_g)[up] = stats->mean()[up] - face.sign * sensitivity;
        record.as_found_offset_g = *record.residual_g;
        session.notes().push_back(fmt::format(
            "{} up; the vertical axis is judged against the saved sensitivity {:.5f}; the "
            "horizontal axes still carry cross-axis coupling and the table's tilt",
            face.name(), sensitivity));
    } else {
        session.notes().push_back(fmt::format(
            "{} up; the vertical axis's residual includes its sensitivity error", face.name()));
    }
    record.part_offset_g = remove_register_offset(record.as_found_offset_g, session.as_found());
    record.as_left_lsb = session.as_found();
    record.checks = check_limits(
        Measurements{record.part_offset_g, record.noise_g, record.residual_g, std::nullopt},
        options.limits);
    record.pass = all_pass(record.checks);
    session.account(record);
    if (auto done = session.complete(); !done) {
        return done.error();
    }
    return record;
}

Result<CalibrationRecord> run_six_operator(const ProcedureEnv& env, const ProcedureOptions& options,
                                           const Persist& persist) {
    auto begun = Session::begin(env, options);
    if (!begun) {
        return begun.error();
    }
    Session& session = *begun;
    const SamplingContext ctx = session.sampling();
    MeasuredFaces progress;
    CalibrationRecord record = session.new_record("six");
    while (true) {
        const std::vector<Face> remaining = remaining_faces(progress.part_reading_g);
        if (remaining.empty()) {
            break;
        }
        env.feedback.prompt(
            fmt::format("turn the board so one of these faces is up: {} ({} of 6 "
                        "done)",
                        face_list(remaining), 6 - remaining.size()));
        auto pose = wait_until_still(ctx, [&](const StillPose& p) -> std::string {
            if (!p.face) {
                return "a face up (the board is between faces)";
            }
            if (progress.part_reading_g[face_index(*p.face)]) {
                return fmt::format("{} is done; turn it to {}", p.face->name(),
                                   face_list(remaining));
            }
            return {};
        });
        if (!pose) {
            return session.fail(pose.error());
        }
        if (!pooled_noise_g(progress)) {
            note_quantisation(session, pose->noise_g);
        }
        const std::size_t samples = six_face_samples(session, progress, pose->noise_g);
        record.samples_per_face = std::max(record.samples_per_face, samples);
        const Face face = *pose->face;
        env.feedback.status(fmt::format("{} is up and still: measuring", face.name()));
        auto stats =
            measure(ctx, samples, fmt::format("averaging face {}", face.name()), pose->settled);
        if (!stats) {
            return session.fail(stats.error());
        }
        const std::optional<Face> seen = detect_face(stats->mean());
        if (!seen || *seen != face) {
            return session.fail(make_error(
                ErrorKind::procedure,
                fmt::format("the board left face {} while it was measured", face.name())));
        }
        const std::size_t i = face_index(face);
        progress.keep(i, remove_register_offset(stats->mean(), session.as_found()), stats->stddev(),
                      stats->count());
        record.faces.push_back(face_average(face, *stats));
    }
    return finish_six(env, options, persist, session, progress, std::nullopt, std::move(record));
}

Result<FixtureStep> run_six_fixture(const ProcedureEnv& env, const ProcedureOptions& options,
                                    Face face, std::optional<SixPositionState> state,
                                    const Persist& persist) {
    auto begun = Session::begin(env, options);
    if (!begun) {
        return begun.error();
    }
    Session& session = *begun;
    const SamplingContext ctx = session.sampling();
    if (!state) {
        state = SixPositionState{};
        state->store_key = env.device.info().store_key;
        state->started_at = options.timestamp;
        state->as_found_lsb = session.as_found();
        state->counts_per_g = session.counts_per_g();
    } else if (state->counts_per_g != session.counts_per_g()) {
        return session.fail(make_error(
            ErrorKind::usage,
            fmt::format("the saved faces were measured at {} counts/g, the device now gives {}; "
                        "start over with `six --clear`",
                        state->counts_per_g, session.counts_per_g())));
    }
    auto pose = wait_until_still(ctx, any_still_pose());
    if (!pose) {
        return session.fail(pose.error());
    }
    if (!pose->face || *pose->face != face) {
        return session.fail(make_error(
            ErrorKind::procedure,
            fmt::format("wrong face: {} is up, expected {}",
                        pose->face ? pose->face->name() : std::string("no face"), face.name())));
    }
    note_quantisation(session, pose->noise_g);
    const std::size_t samples = six_face_samples(session, state->faces, pose->noise_g);
    auto stats =
        measure(ctx, samples, fmt::format("averaging face {}", face.name()), pose->settled);
    if (!stats) {
        return session.fail(stats.error());
    }
    const std::size_t i = face_index(face);
    if (state->faces.part_reading_g[i]) {
        session.notes().push_back(fmt::format("face {} measured again", face.name()));
    }
    state->faces.keep(i, remove_register_offset(stats->mean(), session.as_found()), stats->stddev(),
                      stats->count());

    FixtureStep step;
    step.state = *state;
    CalibrationRecord record = session.new_record("six");
    record.samples_per_face = samples;
    const MeasuredFaces& progress = state->faces;
    for (const Face& f : all_faces) {
        const std::size_t k = face_index(f);
        if (state->faces.part_reading_g[k]) {
            // Raw averages as read: the part's reading with the registers of that call.
            record.faces.push_back(FaceAverage{f.name(), *state->faces.part_reading_g[k],
                                               state->faces.noise_g[k], state->faces.samples[k]});
        }
    }
    const std::vector<Face> remaining = remaining_faces(progress.part_reading_g);
    if (!remaining.empty()) {
        record.procedure = "six --face";
        record.noise_g = stats->stddev();
        auto kept = conclude_kept_step(
            session, options.limits, std::move(record),
            fmt::format("face {} recorded; remaining: {}", face.name(), face_list(remaining)));
        if (!kept) {
            return kept.error();
        }
        step.record = std::move(kept).value();
        return step;
    }
    // The first call's registers are the as-found values of the whole procedure.
    record.as_found_lsb = state->as_found_lsb;
    auto finished = finish_six(env, options, persist, session, progress, face, std::move(record));
    if (!finished) {
        return finished.error();
    }
    step.record = std::move(finished).value();
    step.complete = true;
    return step;
}

Result<CalibrationRecord> run_flat_flip(const ProcedureEnv& env, const ProcedureOptions& options,
                                        const Persist& persist, const AwaitOperator& turned) {
    auto begun = Session::begin(env, options);
    if (!begun) {
        return begun.error();
    }
    Session& session = *begun;
    CalibrationRecord record = session.new_record("flat --flip");
    env.feedback.status(
        fmt::format("lay the board flat with {} up: pose 1 of 2", options.face.name()));
    auto pose1 = measure_flip_pose(options, session, 1);
    if (!pose1) {
        return session.fail(pose1.error());
    }
    record.faces.push_back(face_average(pose1->pose.face, pose1->stats));
    record.faces.back().face += " pose 1";
    env.feedback.prompt(fmt::format(
        "pose 1 measured; turn the board 180 degrees about the vertical axis, {} still up, "
        "and press Enter",
        options.face.name()));
    if (auto go = turned(); !go) {
        return session.fail(go.error());
    }
    auto pose2 = measure_flip_pose(options, session, 2);
    if (!pose2) {
        return session.fail(pose2.error());
    }
    record.samples_per_face = pose2->stats.count();
    record.faces.push_back(face_average(pose2->pose.face, pose2->stats));
    record.faces.back().face += " pose 2";
    return finish_flip(options, persist, session, pose1->pose, pose1->stats.stddev(),
                       pose1->stats.count(), *pose2, std::move(record));
}

Result<FixtureStep> run_flat_flip_pose(const ProcedureEnv& env, const ProcedureOptions& options,
                                       int pose, std::optional<SixPositionState> state,
                                       const Persist& persist) {
    auto begun = Session::begin(env, options);
    if (!begun) {
        return begun.error();
    }
    Session& session = *begun;
    if (pose == 2 && !state) {
        return session.fail(solve_flip(std::nullopt, FlipPose{}).error());
    }
    if (state && state->counts_per_g != session.counts_per_g()) {
        return session.fail(make_error(
            ErrorKind::usage,
            fmt::format("pose 1 was measured at {} counts/g, the device now gives {}; start "
                        "over with `flat --flip --clear`",
                        state->counts_per_g, session.counts_per_g())));
    }
    auto measured = measure_flip_pose(options, session, pose);
    if (!measured) {
        return session.fail(measured.error());
    }
    FixtureStep step;
    if (pose == 1) {
        if (state) {
            session.notes().push_back("pose 1 measured again: the one kept before is replaced");
        }
        step.state = SixPositionState{};
        step.state.store_key = env.device.info().store_key;
        step.state.started_at = options.timestamp;
        step.state.as_found_lsb = session.as_found();
        step.state.counts_per_g = session.counts_per_g();
        keep_pose(step.state, *measured);
        CalibrationRecord record = session.new_record("flat --flip --pose 1");
        record.samples_per_face = measured->stats.count();
        record.faces.push_back(face_average(measured->pose.face, measured->stats));
        record.faces.back().face += " pose 1";
        record.noise_g = measured->stats.stddev();
        auto kept = conclude_kept_step(session, options.limits, std::move(record),
                                       "pose 1 recorded; turn the board 180 degrees about the "
                                       "vertical axis and run `flat --flip --pose 2`");
        if (!kept) {
            return kept.error();
        }
        step.record = std::move(kept).value();
        return step;
    }
    CalibrationRecord record = session.new_record("flat --flip");
    // The first call's registers are the as-found values of the whole procedure.
    record.as_found_lsb = state->as_found_lsb;
    record.samples_per_face = measured->stats.count();
    std::optional<FlipPose> pose1;
    Vec3 pose1_noise{};
    std::size_t pose1_samples = 0;
    if (const std::optional<Face> face = kept_face(*state)) {
        const std::size_t i = face_index(*face);
        pose1 = FlipPose{*face, *state->faces.part_reading_g[i]};
        pose1_noise = state->faces.noise_g[i];
        pose1_samples = state->faces.samples[i];
        // Kept with the registers taken out, as the state holds it.
        record.faces.push_back(FaceAverage{face->name() + " pose 1", pose1->part_reading_g,
                                           pose1_noise, pose1_samples});
    }
    record.faces.push_back(face_average(measured->pose.face, measured->stats));
    record.faces.back().face += " pose 2";
    auto finished = finish_flip(options, persist, session, pose1, pose1_noise, pose1_samples,
                                *measured, std::move(record));
    if (!finished) {
        return finished.error();
    }
    step.record = std::move(finished).value();
    step.complete = true;
    return step;
}

}  // namespace accelcal
