// Undoing a run that ended without its guards: SIGKILL, a crash, a station losing power.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/store.hpp"
#include "device/device.hpp"

namespace accelcal {

// The as-found device of one run, on disk from before the run changes anything until it
// has put the device back or saved what it wrote.
class RunJournal {
  public:
    static Result<RunJournal> begin(const CalibrationStore& store, AccelDevice& device,
                                    std::string command, std::string started_at);
    RunJournal(RunJournal&& other) noexcept;
    RunJournal& operator=(RunJournal&&) = delete;
    RunJournal(const RunJournal&) = delete;
    // Leaves the file: a run that never reached close() is one the next run undoes.
    ~RunJournal() = default;

    // After the procedure: removes the journal if the device is as found or holds the
    // calibration the store has; otherwise keeps it and says why.
    std::optional<std::string> close();

  private:
    RunJournal(const CalibrationStore& store, AccelDevice& device, UnfinishedRun run)
        : store_(&store), device_(&device), run_(std::move(run)) {}

    const CalibrationStore* store_;
    AccelDevice* device_;
    UnfinishedRun run_;
    bool open_ = true;
};

// Before a run changes the device: a buffer a killed program left enabled is disabled, and
// an unfinished run's as-found settings and calibbias are put back. Returns what it did, for
// the operator; a journal that does not validate is an error, and nothing is changed.
Result<std::vector<std::string>> recover_unfinished_run(const CalibrationStore& store,
                                                        AccelDevice& device);

}  // namespace accelcal
