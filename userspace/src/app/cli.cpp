#include "app/cli.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "accelcal/conversions.hpp"
#include "app/lock.hpp"
#include "app/procedures.hpp"
#include "app/recovery.hpp"
#include "app/store.hpp"
#include "device/device.hpp"

#ifndef IIO_ACCEL_CAL_VERSION
#define IIO_ACCEL_CAL_VERSION "unknown"
#endif

namespace accelcal {

namespace {

struct GlobalOptions {
    std::string device;
    std::string uri = "local:";
    bool json = false;
    std::string log_file;
    std::string limits_file;
    std::string serial;
    std::string store_dir = "/var/lib/iio-accel-cal";
    std::size_t samples = 0;
    std::optional<double> odr;
    double timeout_s = std::chrono::duration<double>(ProcedureOptions{}.timeout).count();
};

// An hour: a station waits seconds for a still board and an operator takes minutes to turn
// one; a run still waiting after that holds the device's lock for a board nobody handles.
constexpr double max_timeout_s = 3600.0;
// The family's fastest output data rate (MMA8451Q/8452Q/8453Q data sheets).
constexpr double max_odr_hz = 800.0;

struct CommandOptions {
    std::string face = "+Z";
    bool flip = false;
    int flip_pose = 0;  // 0: operator mode
    bool flip_clear = false;
    std::string six_face;
    bool six_clear = false;
    std::string method = "midpoint";
    bool restore_if_present = false;
};

int exit_code_for(const Error& error) {
    switch (error.kind) {
        case ErrorKind::usage:
            return exit_usage;
        case ErrorKind::device:
            return exit_device_error;
        case ErrorKind::procedure:
        case ErrorKind::range:
            return exit_procedure_failed;
        case ErrorKind::store:
            return exit_store_error;
    }
    return exit_device_error;
}

std::string utc_timestamp() {
    const std::time_t now = std::time(nullptr);
    std::tm parts{};
    gmtime_r(&now, &parts);
    std::array<char, 32> text{};
    std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &parts);
    return text.data();
}

// CLI11's range checks let nan through (every comparison with it is false) and its
// conversion reads "inf" as a number, so the text is checked here before it is converted.
CLI::Validator positive_finite_at_most(double at_most, const std::string& unit) {
    return CLI::Validator(
        [at_most, unit](std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || value <= 0.0 ||
                value > at_most) {
                return fmt::format("{} is not a number of {} over 0 and at most {}", text, unit,
                                   at_most);
            }
            return {};
        },
        fmt::format("(0, {}]", at_most));
}

// The --log file, opened for append when the run starts, so that a path that cannot be
// written stops the run before the device is touched, and held open so that every line
// goes to the file that was checked.
class LogFile {
  public:
    static Result<LogFile> open(const std::string& path) {
        std::ofstream stream(path, std::ios::app);
        if (!stream) {
            return make_error(
                ErrorKind::store,
                fmt::format("--log {}: cannot open it to append: {}", path, std::strerror(errno)));
        }
        return LogFile(path, std::move(stream));
    }

    // Flushed line by line: a write error must show while the run can still fail, and a
    // line left in the buffer is lost with the station.
    Result<void> append(const nlohmann::json& doc) {
        errno = 0;
        stream_ << doc.dump() << '\n' << std::flush;
        if (!stream_) {
            return make_error(ErrorKind::store,
                              fmt::format("--log {}: the record could not be written: {}", path_,
                                          errno != 0 ? std::strerror(errno) : "write error"));
        }
        return success();
    }

  private:
    LogFile(std::string path, std::ofstream stream)
        : path_(std::move(path)), stream_(std::move(stream)) {}

    std::string path_;
    std::ofstream stream_;
};

class TerminalFeedback : public Feedback {
  public:
    TerminalFeedback() : tty_(::isatty(STDERR_FILENO) == 1) {}
    ~TerminalFeedback() override { end_progress(); }

    void prompt(std::string_view message) override {
        end_progress();
        std::cerr << ">>> " << message << std::endl;
    }
    void status(std::string_view message) override {
        end_progress();
        std::cerr << message << std::endl;
    }
    void progress(std::string_view what, std::size_t done, std::size_t total) override {
        if (tty_) {
            std::cerr << fmt::format("\r{}: {}/{} samples", what, done, total) << std::flush;
            in_progress_ = done < total;
            if (!in_progress_) {
                std::cerr << std::endl;
            }
        } else if (done == total) {
            std::cerr << fmt::format("{}: {} samples", what, total) << std::endl;
        }
    }

  private:
    void end_progress() {
        if (in_progress_) {
            std::cerr << std::endl;
            in_progress_ = false;
        }
    }
    bool tty_;
    bool in_progress_ = false;
};

// The operator's Enter between flip's poses: one line on stdin. Polled, so that Ctrl-C
// (which only raises the cancel flag) ends the wait too; the end of the input is a cancel,
// as a station whose operator closed the terminal cannot turn the board either.
Result<void> wait_for_line(const CancelToken& cancel) {
    while (true) {
        if (cancel.cancelled()) {
            return make_error(ErrorKind::procedure, "interrupted at the prompt");
        }
        pollfd input{STDIN_FILENO, POLLIN, 0};
        const int ready = ::poll(&input, 1, 200);
        if (ready < 0 && errno != EINTR) {
            return make_error(ErrorKind::procedure, fmt::format("reading the operator's Enter: {}",
                                                                std::strerror(errno)));
        }
        if (ready <= 0) {
            continue;
        }
        char c = 0;
        const ssize_t got = ::read(STDIN_FILENO, &c, 1);
        if (got < 0 && errno == EINTR) {
            continue;
        }
        if (got <= 0) {
            return make_error(ErrorKind::procedure,
                              "cancelled: the input ended before the board was turned");
        }
        if (c == '\n') {
            return success();
        }
    }
}

// Where results go: a table or JSON on stdout, errors on stderr, and a line each in the
// --log file. A document the log did not take fails the run with exit 5 whatever it says:
// the log is the board's history, and a board without one has to be run again.
class Reporter {
  public:
    Reporter(bool json, std::optional<LogFile>& log) : json_(json), log_(log) {}

    int record(const CalibrationRecord& record, std::string_view command) {
        const nlohmann::json doc = to_json(record, command);
        if (json_) {
            std::cout << doc.dump(2) << std::endl;
        } else {
            std::cout << render_table(record);
        }
        return logged(doc, record.pass ? exit_pass : exit_limits_failed);
    }

    // A register write outside a procedure (reset, restore): `text` for the tty.
    int action(const nlohmann::json& doc, const std::string& text) {
        if (json_) {
            std::cout << doc.dump(2) << std::endl;
        } else {
            std::cout << text;
        }
        return logged(doc, exit_pass);
    }

    int error(const Error& error, const RecordHeader& header) {
        const int code = exit_code_for(error);
        std::cerr << "iio-accel-cal: " << error.message << std::endl;
        nlohmann::json doc = to_json(header);
        doc["pass"] = false;
        doc["error"] = error.message;
        doc["exit_code"] = code;
        if (json_) {
            std::cout << doc.dump(2) << std::endl;
        }
        return logged(doc, code);
    }

  private:
    int logged(const nlohmann::json& doc, int code) {
        if (!log_) {
            return code;
        }
        if (auto written = log_->append(doc); !written) {
            std::cerr << "iio-accel-cal: " << written.error().message << std::endl;
            return exit_store_error;
        }
        return code;
    }

    bool json_;
    std::optional<LogFile>& log_;
};

class Command {
  public:
    Command(const GlobalOptions& global, std::string command, const CancelToken& cancel)
        : global_(global),
          command_(std::move(command)),
          started_at_(utc_timestamp()),
          cancel_(cancel),
          reporter_(global.json, log_),
          store_(global.store_dir) {}

    int run(const std::string& name, const CommandOptions& options) {
        if (!global_.log_file.empty()) {
            auto log = LogFile::open(global_.log_file);
            if (!log) {
                return report_error(log.error());
            }
            log_.emplace(std::move(*log));
        }
        auto limits = load_limits();
        if (!limits) {
            return report_error(limits.error());
        }
        limits_ = *limits;
        // Bad arguments are reported before the device is touched.
        auto procedure_options = make_procedure_options(options);
        if (!procedure_options) {
            return report_error(procedure_options.error());
        }
        if (!options.six_face.empty() && !parse_face(options.six_face)) {
            return report_error(
                make_error(ErrorKind::usage,
                           fmt::format("--face {}: use +X -X +Y -Y +Z or -Z", options.six_face)));
        }
        if (name == "list") {
            return list();
        }
        auto context = open_iio_context(global_.uri, global_.serial);
        if (!context) {
            return report_error(context.error());
        }
        auto device = (*context)->open(global_.device);
        if (!device) {
            return report_error(device.error());
        }
        device_ = device->get();
        info_ = device_->info();
        if (name == "show") {
            return show();
        }
        // Checked before the lock, which would create the store directory: at boot the
        // unit's sandbox leaves it read-only, and a board never calibrated has no store.
        if (name == "restore" && options.restore_if_present) {
            auto saved = store_.load(info_.store_key);
            if (saved && !*saved) {
                return nothing_to_restore();
            }
        }
        // Everything else changes the device: one run per device at a time.
        auto lock = DeviceLock::acquire(store_.directory(), info_.store_key);
        if (!lock) {
            return report_error(lock.error());
        }
        auto recovered = recover_unfinished_run(store_, *device_);
        if (!recovered) {
            return report_error(recovered.error());
        }
        for (const std::string& note : *recovered) {
            std::cerr << "iio-accel-cal: " << note << std::endl;
        }
        if (name == "reset") {
            return write_registers({0, 0, 0}, "reset");
        }
        if (name == "restore") {
            return restore();
        }
        // A store file that fails validation stops the run before anything is written.
        auto saved = store_.load(info_.store_key);
        if (!saved) {
            return report_error(saved.error());
        }
        if (name == "six" && options.six_clear) {
            return clear_pose_state(PoseStateKind::six);
        }
        if (name == "flat" && options.flip_clear) {
            return clear_pose_state(PoseStateKind::flip);
        }
        auto journal = RunJournal::begin(store_, *device_, name, procedure_options->timestamp);
        if (!journal) {
            return report_error(journal.error());
        }
        const int code = run_procedure(name, options, *procedure_options, *saved);
        if (const auto kept = journal->close(); kept) {
            std::cerr << "iio-accel-cal: " << *kept << std::endl;
        }
        return code;
    }

  private:
    int run_procedure(const std::string& name, const CommandOptions& options,
                      const ProcedureOptions& procedure_options,
                      const std::optional<StoredCalibration>& saved) {
        TerminalFeedback feedback;
        const ProcedureEnv env{*device_, feedback, cancel_};
        const Persist persist = [this](const CalibrationRecord& record) { return save(record); };
        if (name == "flat" && options.flip) {
            return flip(env, procedure_options, options, persist);
        }
        if (name == "flat") {
            return finish(run_flat(env, procedure_options, persist));
        }
        if (name == "zero") {
            return finish(run_zero(env, procedure_options, persist));
        }
        if (name == "verify") {
            ProcedureOptions verify_options = procedure_options;
            if (saved) {
                verify_options.saved_sensitivity = saved->sensitivity;
            }
            return finish(run_verify(env, verify_options));
        }
        if (name == "six") {
            return six(env, procedure_options, options, persist);
        }
        return report_error(make_error(ErrorKind::usage, "no command given; see --help"));
    }

    int clear_pose_state(PoseStateKind kind) {
        if (auto r = store_.clear_six_state(info_.store_key, kind); !r) {
            return report_error(r.error());
        }
        std::cerr << (kind == PoseStateKind::flip ? "flat --flip pose 1" : "six-position state")
                  << " discarded for " << info_.store_key << std::endl;
        return exit_pass;
    }

    Result<Limits> load_limits() const {
        if (global_.limits_file.empty()) {
            return Limits{};
        }
        std::ifstream in(global_.limits_file);
        if (!in) {
            return make_error(ErrorKind::usage,
                              fmt::format("cannot read limits file {}: {}", global_.limits_file,
                                          std::strerror(errno)));
        }
        // A directory opens, and the stream hides its read error as an empty text.
        std::error_code ec;
        if (std::filesystem::is_directory(global_.limits_file, ec)) {
            return make_error(
                ErrorKind::usage,
                fmt::format("cannot read limits file {}: a directory", global_.limits_file));
        }
        std::ostringstream text;
        text << in.rdbuf();
        auto parsed = parse_limits(text.str());
        if (!parsed) {
            return make_error(ErrorKind::usage,
                              fmt::format("{}: {}", global_.limits_file, parsed.error().message));
        }
        return parsed;
    }

    Result<ProcedureOptions> make_procedure_options(const CommandOptions& options) const {
        ProcedureOptions p;
        p.limits = limits_;
        if (global_.samples > 0) {
            p.samples = global_.samples;
        }
        p.odr = global_.odr;
        const std::optional<Face> face = parse_face(options.face);
        if (!face) {
            return make_error(ErrorKind::usage,
                              fmt::format("--face {}: use +X -X +Y -Y +Z or -Z", options.face));
        }
        p.face = *face;
        p.timeout = std::chrono::duration_cast<std::chrono::milliseconds>(
            std::chrono::duration<double>(global_.timeout_s));
        p.six_method =
            options.method == "midpoint" ? SixMethod::midpoint : SixMethod::mean_of_zero_g_faces;
        p.serial = global_.serial;
        p.tool_version = IIO_ACCEL_CAL_VERSION;
        p.timestamp = started_at_;
        return p;
    }

    Result<void> save(const CalibrationRecord& record) const {
        StoredCalibration c;
        c.store_key = info_.store_key;
        c.device_key = stable_store_key(info_);
        c.procedure = record.procedure;
        c.serial = record.serial;
        c.saved_at = record.timestamp;
        c.calibbias_lsb = record.as_left_lsb.value_or(record.as_found_lsb);
        if (record.six) {
            c.sensitivity = record.six->sensitivity;
        }
        return store_.save(c);
    }

    int six(const ProcedureEnv& env, const ProcedureOptions& p, const CommandOptions& options,
            const Persist& persist) {
        if (options.six_face.empty()) {
            return finish(run_six_operator(env, p, persist));
        }
        const std::optional<Face> face = parse_face(options.six_face);
        if (!face) {
            return report_error(
                make_error(ErrorKind::usage,
                           fmt::format("--face {}: use +X -X +Y -Y +Z or -Z", options.six_face)));
        }
        return fixture_step(PoseStateKind::six, [&](std::optional<SixPositionState> state) {
            return run_six_fixture(env, p, *face, std::move(state), persist);
        });
    }

    int flip(const ProcedureEnv& env, const ProcedureOptions& p, const CommandOptions& options,
             const Persist& persist) {
        if (options.flip_pose == 0) {
            return finish(
                run_flat_flip(env, p, persist, [this] { return wait_for_line(cancel_); }));
        }
        return fixture_step(PoseStateKind::flip, [&](std::optional<SixPositionState> state) {
            return run_flat_flip_pose(env, p, options.flip_pose, std::move(state), persist);
        });
    }

    // One call of a fixture-mode procedure: the poses kept so far, if they are this board's,
    // in; the state out, kept until the step that completes removes it.
    int fixture_step(
        PoseStateKind kind,
        const std::function<Result<FixtureStep>(std::optional<SixPositionState>)>& step_with) {
        auto state = store_.load_six_state(info_.store_key, kind);
        if (!state) {
            return report_error(state.error());
        }
        if (*state && !(**state).serial.empty() && !global_.serial.empty() &&
            (**state).serial != global_.serial) {
            return report_error(make_error(
                ErrorKind::usage,
                kind == PoseStateKind::flip
                    ? fmt::format("the kept pose 1 is board {}'s, not {}'s: finish that board "
                                  "or discard it with `flat --flip --clear`",
                                  (**state).serial, global_.serial)
                    : fmt::format("the six-position faces measured so far are board {}'s, not "
                                  "{}'s: finish that board or discard them with `six --clear`",
                                  (**state).serial, global_.serial)));
        }
        auto step = step_with(*state);
        if (!step) {
            return report_error(step.error());
        }
        if (step->complete) {
            if (auto r = store_.clear_six_state(info_.store_key, kind); !r) {
                return report_error(r.error());
            }
        } else {
            if (!global_.serial.empty()) {
                step->state.serial = global_.serial;
            }
            if (auto r = store_.save_six_state(step->state, kind); !r) {
                return report_error(r.error());
            }
        }
        return emit(step->record);
    }

    int finish(const Result<CalibrationRecord>& record) {
        if (!record) {
            return report_error(record.error());
        }
        return emit(*record);
    }

    int emit(const CalibrationRecord& record) { return reporter_.record(record, command_); }
    int report_error(const Error& error) { return reporter_.error(error, header()); }

    // info_ is empty until the device is open, and so is the header's device then.
    RecordHeader header() const {
        return {command_, info_, global_.serial, IIO_ACCEL_CAL_VERSION, started_at_};
    }

    int list() {
        auto context = open_iio_context(global_.uri, global_.serial);
        if (!context) {
            return report_error(context.error());
        }
        nlohmann::json devices = nlohmann::json::array();
        for (const DeviceInfo& d : (*context)->accelerometers()) {
            if (global_.json) {
                devices.push_back(to_json(d));
            } else {
                std::cout << fmt::format("{}\t{}\t{}\t{}\n", d.id, d.name,
                                         d.label.empty() ? "-" : d.label, d.store_key);
            }
        }
        if (global_.json) {
            // Many devices, so no `device`; the rest of a header, for the same readers.
            const nlohmann::json doc{{"schema_version", record_schema_version},
                                     {"command", command_},
                                     {"tool_version", IIO_ACCEL_CAL_VERSION},
                                     {"timestamp", started_at_},
                                     {"devices", devices}};
            std::cout << doc.dump(2) << std::endl;
        }
        return exit_pass;
    }

    int show() {
        auto calibbias = device_->calibbias();
        if (!calibbias) {
            return report_error(calibbias.error());
        }
        auto scale = device_->scale();
        if (!scale) {
            return report_error(scale.error());
        }
        auto odr = device_->sampling_frequency();
        if (!odr) {
            return report_error(odr.error());
        }
        auto saved = store_.load(info_.store_key);
        auto state = store_.load_six_state(info_.store_key);
        nlohmann::json doc = to_json(header());
        doc["scale"] = *scale;
        doc["sampling_frequency"] = *odr;
        doc["calibbias_lsb"] = {(*calibbias)[0], (*calibbias)[1], (*calibbias)[2]};
        doc["calibbias_mg"] = {off_lsb_to_mg((*calibbias)[0]), off_lsb_to_mg((*calibbias)[1]),
                               off_lsb_to_mg((*calibbias)[2])};
        if (auto cpg = counts_per_g_from_scale(*scale); cpg) {
            doc["counts_per_g"] = *cpg;
        }
        if (device_->has_oversampling()) {
            if (auto osr = device_->oversampling_ratio(); osr) {
                doc["oversampling_ratio"] = *osr;
            }
        }
        if (!saved) {
            doc["saved_error"] = saved.error().message;
        } else if (*saved) {
            const StoredCalibration& c = **saved;
            doc["saved"] = {
                {"calibbias_lsb", {c.calibbias_lsb[0], c.calibbias_lsb[1], c.calibbias_lsb[2]}},
                {"procedure", c.procedure},
                {"serial", c.serial},
                {"saved_at", c.saved_at}};
            if (c.sensitivity) {
                doc["saved"]["sensitivity"] = {(*c.sensitivity)[0], (*c.sensitivity)[1],
                                               (*c.sensitivity)[2]};
            }
        }
        if (state && *state) {
            nlohmann::json faces = nlohmann::json::array();
            for (const Face& f : all_faces) {
                if ((**state).faces.part_reading_g[face_index(f)]) {
                    faces.push_back(f.name());
                }
            }
            doc["six_faces_measured"] = faces;
        }
        if (global_.json) {
            std::cout << doc.dump(2) << std::endl;
            return exit_pass;
        }
        std::cout << fmt::format("device      {} ({}), label {}, key {}\n", info_.name, info_.id,
                                 info_.label.empty() ? "-" : info_.label, info_.store_key);
        std::cout << fmt::format("scale       {} m/s^2 per count", *scale);
        if (doc.contains("counts_per_g")) {
            std::cout << fmt::format(" ({} counts/g)", doc["counts_per_g"].get<int>());
        }
        std::cout << fmt::format("\nodr         {} Hz\n", *odr);
        std::cout << fmt::format("calibbias   X {} Y {} Z {} LSB ({:+.2f} {:+.2f} {:+.2f} mg)\n",
                                 (*calibbias)[0], (*calibbias)[1], (*calibbias)[2],
                                 off_lsb_to_mg((*calibbias)[0]), off_lsb_to_mg((*calibbias)[1]),
                                 off_lsb_to_mg((*calibbias)[2]));
        if (!saved) {
            std::cout << "saved       unusable: " << saved.error().message << "\n";
        } else if (*saved) {
            const StoredCalibration& c = **saved;
            std::cout << fmt::format("saved       X {} Y {} Z {} LSB by {} at {}\n",
                                     c.calibbias_lsb[0], c.calibbias_lsb[1], c.calibbias_lsb[2],
                                     c.procedure, c.saved_at);
        } else {
            std::cout << "saved       none in " << store_.directory().string() << "\n";
        }
        if (doc.contains("six_faces_measured")) {
            std::cout << "six state   faces measured: " << doc["six_faces_measured"].dump() << "\n";
        }
        return exit_pass;
    }

    int write_registers(const Triple& lsb, const std::string& what) {
        auto before = device_->calibbias();
        if (!before) {
            return report_error(before.error());
        }
        for (Axis axis : all_axes) {
            if (auto r = device_->set_calibbias(axis, lsb[index(axis)]); !r) {
                // Half-written registers are worse than the old ones: put those back.
                for (Axis back : all_axes) {
                    (void)device_->set_calibbias(back, (*before)[index(back)]);
                }
                return report_error(make_error(
                    r.error().kind, r.error().message + "; previous calibbias restored"));
            }
        }
        auto after = device_->calibbias();
        if (!after) {
            return report_error(after.error());
        }
        if (*after != lsb) {
            return report_error(make_error(
                ErrorKind::device,
                fmt::format("{}: calibbias reads back {} {} {}, not {} {} {}", what, (*after)[0],
                            (*after)[1], (*after)[2], lsb[0], lsb[1], lsb[2])));
        }
        nlohmann::json doc = action_record(what);
        doc["as_found_lsb"] = {(*before)[0], (*before)[1], (*before)[2]};
        doc["as_left_lsb"] = {lsb[0], lsb[1], lsb[2]};
        return reporter_.action(
            doc, fmt::format("{}: calibbias X {} Y {} Z {} LSB (was {} {} {})\n", what, lsb[0],
                             lsb[1], lsb[2], (*before)[0], (*before)[1], (*before)[2]));
    }

    nlohmann::json action_record(const std::string& what) const {
        nlohmann::json doc = to_json(header());
        doc["procedure"] = what;
        doc["pass"] = true;
        return doc;
    }

    // restore --if-present on a board with no saved file: a pass that wrote nothing.
    int nothing_to_restore() {
        const std::string note = fmt::format("no saved calibration for {} in {}; nothing written",
                                             info_.store_key, store_.directory().string());
        nlohmann::json doc = action_record("restore");
        doc["written"] = false;
        doc["note"] = note;
        return reporter_.action(doc, "restore: " + note + "\n");
    }

    int restore() {
        auto saved = store_.load(info_.store_key);
        if (!saved) {
            return report_error(saved.error());
        }
        if (!*saved) {
            return report_error(make_error(
                ErrorKind::store, fmt::format("no saved calibration for {} in {}", info_.store_key,
                                              store_.directory().string())));
        }
        // The store is keyed by device, not board: a board swapped into the same slot, or
        // re-serialised, must not take another board's calibration.
        if (!global_.serial.empty() && !(**saved).serial.empty() &&
            (**saved).serial != global_.serial) {
            return report_error(make_error(
                ErrorKind::store,
                fmt::format("the saved calibration for {} was made for board {}, not {}: "
                            "calibrate this board",
                            info_.store_key, (**saved).serial, global_.serial)));
        }
        return write_registers((**saved).calibbias_lsb, "restore");
    }

    const GlobalOptions& global_;
    const std::string command_;
    const std::string started_at_;
    const CancelToken& cancel_;
    std::optional<LogFile> log_;  // before reporter_, which writes to it
    Reporter reporter_;
    CalibrationStore store_;
    Limits limits_;
    AccelDevice* device_ = nullptr;
    DeviceInfo info_;
};

// The records' `command`: the subcommand and those of its options that choose what it
// does, in one spelling whatever the order given, so a log can be grouped by it. Global
// options (--odr, --samples, ...) are not in it.
std::string command_text(const std::string& name, const CommandOptions& options) {
    if (name == "flat" && options.flip_clear) {
        return "flat --flip --clear";
    }
    if (name == "flat" && options.flip) {
        return options.flip_pose == 0 ? "flat --flip --face " + options.face
                                      : fmt::format("flat --flip --pose {} --face {}",
                                                    options.flip_pose, options.face);
    }
    if (name == "flat") {
        return "flat --face " + options.face;
    }
    if (name == "six") {
        if (options.six_clear) {
            return "six --clear";
        }
        const std::string method = " --method " + options.method;
        return options.six_face.empty() ? "six" + method
                                        : "six --face " + options.six_face + method;
    }
    if (name == "restore" && options.restore_if_present) {
        return "restore --if-present";
    }
    return name;
}

}  // namespace

int run_cli(int argc, char** argv, const CancelToken& cancel) {
    CLI::App app{
        "iio-accel-cal: offset calibration of MMA8451Q/8452Q/8453Q accelerometers over IIO, "
        "after NXP AN4069 (flat and six-position), with rounding to nearest, rollback on "
        "failure and a saved calibration per device."};
    app.set_version_flag("--version", IIO_ACCEL_CAL_VERSION);
    app.require_subcommand(1);
    app.fallthrough();
    GlobalOptions global;
    CommandOptions options;
    app.add_option("-d,--device", global.device,
                   "IIO device id, name or label (default: the only accelerometer)");
    app.add_option("--uri", global.uri, "libiio context URI: local: or ip:HOST")
        ->capture_default_str();
    app.add_flag("--json", global.json, "print the result as JSON on stdout");
    app.add_option("--log", global.log_file,
                   "append one JSON line per run to FILE; a FILE that cannot be opened or "
                   "written fails the run (exit 5)")
        ->option_text("FILE");
    const Limits limits;
    app.add_option("--limits", global.limits_file,
                   fmt::format("JSON pass/fail limits (defaults): offset_mg ({}), "
                               "sensitivity_error_pct ({}), noise_mg ({}), residual_mg ({})",
                               limits.max_offset_mg, limits.max_sensitivity_error_pct,
                               limits.max_noise_mg, limits.max_residual_mg));
    app.add_option("--serial", global.serial, "board serial number for the records");
    app.add_option("--store", global.store_dir, "directory of saved calibrations")
        ->capture_default_str();
    const ProcedureOptions procedure;
    app.add_option("--samples", global.samples,
                   fmt::format("samples per measurement (default: from the measured noise, so "
                               "that it adds at most {} mg at {} sigma, up to {})",
                               procedure.noise_target_g * 1e3, procedure.noise_sigmas,
                               procedure.max_samples))
        ->check(CLI::Range(std::size_t{16}, std::size_t{1000000}));
    app.add_option_function<double>(
           "--odr", [&global](double hz) { global.odr = hz; },
           "sampling frequency to calibrate at, Hz, one the device offers (default: the "
           "fastest it offers)")
        ->check(positive_finite_at_most(max_odr_hz, "Hz"));
    app.add_option("--timeout", global.timeout_s, "seconds to wait for a still board or a face")
        ->check(positive_finite_at_most(max_timeout_s, "seconds"))
        ->capture_default_str();

    app.add_subcommand("list", "list the IIO accelerometers in the context");
    auto* flat = app.add_subcommand(
        "flat",
        "flat method: the board lies with one face up (default +Z); measures, writes the "
        "offsets rounded to nearest, checks the write and refines once");
    flat->add_option("--face", options.face, "face that is up: +X -X +Y -Y +Z -Z")
        ->capture_default_str();
    auto* flip = flat->add_flag(
        "--flip", options.flip,
        "two poses, the second turned 180 degrees about the vertical axis, so the table's "
        "tilt cancels; prompts on stderr and reads a line on stdin between them");
    flat->add_option("--pose", options.flip_pose,
                     "fixture mode of --flip: measure pose 1 and keep it, or pose 2 and finish")
        ->check(CLI::IsMember({1, 2}))
        ->needs(flip);
    flat->add_flag("--clear", options.flip_clear, "discard a kept --flip pose 1")
        ->needs(flip)
        ->excludes("--pose");
    auto* six = app.add_subcommand(
        "six",
        "six-position method: without --face, prompts for each face and waits for it; with "
        "--face F, measures that face only and keeps it in the store until all six are done");
    six->add_option("--face", options.six_face, "fixture mode: the face up for this call");
    six->add_flag("--clear", options.six_clear, "discard the fixture-mode faces measured so far");
    six->add_option("--method", options.method,
                    "offset from the midpoint of +1 g and -1 g (midpoint: a tilted face "
                    "moves it by the tilt's cosine only) or the mean of the four 0 g faces "
                    "(mean4: takes the faces' tilt as offset)")
        ->check(CLI::IsMember({"mean4", "midpoint"}))
        ->capture_default_str();
    app.add_subcommand("zero",
                       "the current (tilted) pose becomes zero, as far as the offset registers "
                       "reach (-250..+248 mg)");
    app.add_subcommand("show", "show the device's calibbias, settings and saved calibration");
    app.add_subcommand("reset", "set the offset registers to 0");
    app.add_subcommand("verify", "measure the residual on the face that is up, write nothing");
    auto* restore =
        app.add_subcommand("restore", "write the saved calibration back (after a reset or reboot)");
    restore->add_flag("--if-present", options.restore_if_present,
                      "a device with no saved calibration is not an error: say so, write "
                      "nothing and exit 0 (a corrupt file still fails)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 says "A subcommand is required" of a misspelt one, which hides the typo.
        if (app.get_subcommands().empty() && !app.remaining().empty() &&
            app.remaining().front().rfind('-', 0) != 0) {
            std::vector<std::string> names;
            for (const CLI::App* sub : app.get_subcommands({})) {
                names.push_back(sub->get_name());
            }
            std::cerr << fmt::format("iio-accel-cal: unknown command \"{}\"; the commands are {}\n",
                                     app.remaining().front(), fmt::join(names, " "));
            return exit_usage;
        }
        const int rc = app.exit(e);
        return rc == 0 ? exit_pass : exit_usage;
    }
    const std::string name = app.get_subcommands().front()->get_name();
    Command command(global, command_text(name, options), cancel);
    return command.run(name, options);
}

}  // namespace accelcal
