#include "app/recovery.hpp"

#include <fmt/format.h>

#include "app/safety.hpp"

namespace accelcal {

namespace {

// Whether the registers hold what this run saved: it got past its save before it ended,
// so its calibration stands. saved_at is the run's own start time, hence >=.
bool saved_by(const CalibrationStore& store, const UnfinishedRun& run, const Triple& registers) {
    auto saved = store.load(run.store_key);
    return saved && *saved && (**saved).calibbias_lsb == registers &&
           (**saved).saved_at >= run.started_at;
}

}  // namespace

Result<RunJournal> RunJournal::begin(const CalibrationStore& store, AccelDevice& device,
                                     std::string command, std::string started_at) {
    UnfinishedRun run;
    run.store_key = device.info().store_key;
    run.command = std::move(command);
    run.started_at = std::move(started_at);
    auto settings = read_settings(device);
    if (!settings) {
        return settings.error();
    }
    run.settings = *settings;
    auto calibbias = device.calibbias();
    if (!calibbias) {
        return calibbias.error();
    }
    run.calibbias_lsb = *calibbias;
    if (auto saved = store.save_unfinished_run(run); !saved) {
        return saved.error();
    }
    return RunJournal(store, device, std::move(run));
}

RunJournal::RunJournal(RunJournal&& other) noexcept
    : store_(other.store_),
      device_(other.device_),
      run_(std::move(other.run_)),
      open_(other.open_) {
    other.open_ = false;
}

std::optional<std::string> RunJournal::close() {
    if (!open_) {
        return std::nullopt;
    }
    open_ = false;
    const std::string kept = fmt::format("{} kept for the next run, which restores the device",
                                         store_->unfinished_run_path(run_.store_key).string());
    auto settings = read_settings(*device_);
    auto calibbias = device_->calibbias();
    if (!settings || !calibbias) {
        return fmt::format("the device could not be read after the run: {}", kept);
    }
    if (*settings != run_.settings) {
        return fmt::format("the device's settings are not as found after the run: {}", kept);
    }
    if (*calibbias != run_.calibbias_lsb && !saved_by(*store_, run_, *calibbias)) {
        return fmt::format("the calibbias is neither as found nor saved after the run: {}", kept);
    }
    if (auto removed = store_->clear_unfinished_run(run_.store_key); !removed) {
        return removed.error().message;
    }
    return std::nullopt;
}

Result<std::vector<std::string>> recover_unfinished_run(const CalibrationStore& store,
                                                        AccelDevice& device) {
    // Validated first: a journal that is refused stops the run before anything changes.
    auto unfinished = store.load_unfinished_run(device.info().store_key);
    if (!unfinished) {
        return unfinished.error();
    }
    std::vector<std::string> notes;
    auto released = device.release_abandoned_buffer();
    if (!released) {
        return released.error();
    }
    if (*released) {
        notes.push_back(**released);
    }
    if (!*unfinished) {
        return notes;
    }
    const UnfinishedRun& run = **unfinished;
    const std::string what =
        fmt::format("the {} run started at {} did not finish", run.command, run.started_at);
    if (auto restored = apply_settings(device, run.settings); !restored) {
        return make_error(restored.error().kind,
                          fmt::format("{}; {}", what, restored.error().message));
    }
    auto calibbias = device.calibbias();
    if (!calibbias) {
        return make_error(calibbias.error().kind, fmt::format("{}; reading calibbias: {}", what,
                                                              calibbias.error().message));
    }
    std::string registers = "its calibration was saved and stays";
    if (*calibbias == run.calibbias_lsb) {
        registers = "the calibbias was as found";
    } else if (!saved_by(store, run, *calibbias)) {
        for (Axis axis : all_axes) {
            if (auto r = device.set_calibbias(axis, run.calibbias_lsb[index(axis)]); !r) {
                return make_error(r.error().kind, fmt::format("{}; restoring calibbias: {}", what,
                                                              r.error().message));
            }
        }
        registers = fmt::format("the as-found calibbias {} {} {} is back (it read {} {} {})",
                                run.calibbias_lsb[0], run.calibbias_lsb[1], run.calibbias_lsb[2],
                                (*calibbias)[0], (*calibbias)[1], (*calibbias)[2]);
    }
    if (auto removed = store.clear_unfinished_run(run.store_key); !removed) {
        return removed.error();
    }
    notes.push_back(fmt::format("{}: its as-found settings are back, {}", what, registers));
    return notes;
}

}  // namespace accelcal
