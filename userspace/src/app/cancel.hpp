// Ctrl-C arrives as a flag the sampling loops poll, so every abort takes the rollback path.
#pragma once

#include <atomic>

namespace accelcal {

class CancelToken {
  public:
    void cancel() { cancelled_.store(true); }
    bool cancelled() const { return cancelled_.load(); }

  private:
    std::atomic<bool> cancelled_{false};
};

}  // namespace accelcal
