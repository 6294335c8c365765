// The calibration store on disk: one file per device, replaced atomically.
#pragma once

#include <filesystem>
#include <optional>

#include "accelcal/store_format.hpp"

namespace accelcal {

class CalibrationStore {
  public:
    explicit CalibrationStore(std::filesystem::path directory) : directory_(std::move(directory)) {}

    const std::filesystem::path& directory() const { return directory_; }
    std::filesystem::path calibration_path(const std::string& key) const;
    std::filesystem::path six_state_path(const std::string& key,
                                         PoseStateKind kind = PoseStateKind::six) const;
    std::filesystem::path unfinished_run_path(const std::string& key) const;

    // Nothing saved yet is not an error; a file that does not validate is.
    Result<std::optional<StoredCalibration>> load(const std::string& key) const;
    Result<void> save(const StoredCalibration& calibration) const;

    // The fixture-mode poses kept between calls: six's faces, or flat --flip's pose 1.
    Result<std::optional<SixPositionState>> load_six_state(
        const std::string& key, PoseStateKind kind = PoseStateKind::six) const;
    Result<void> save_six_state(const SixPositionState& state,
                                PoseStateKind kind = PoseStateKind::six) const;
    Result<void> clear_six_state(const std::string& key,
                                 PoseStateKind kind = PoseStateKind::six) const;

    Result<std::optional<UnfinishedRun>> load_unfinished_run(const std::string& key) const;
    Result<void> save_unfinished_run(const UnfinishedRun& run) const;
    Result<void> clear_unfinished_run(const std::string& key) const;

  private:
    Result<void> ensure_directory() const;
    // Makes a rename or removal in the store directory last through a power loss.
    void sync_directory() const;
    Result<std::optional<std::string>> read_if_present(const std::filesystem::path& path) const;
    Result<void> remove_if_present(const std::filesystem::path& path) const;
    Result<void> replace_atomically(const std::filesystem::path& path,
                                    const std::string& text) const;

    std::filesystem::path directory_;
};

}  // namespace accelcal
