// What the operator sees while a procedure runs.
#pragma once

#include <string_view>

namespace accelcal {

class Feedback {
  public:
    virtual ~Feedback() = default;
    virtual void prompt(std::string_view message) = 0;  // an instruction to the operator
    virtual void status(std::string_view message) = 0;  // what the tool is waiting for
    virtual void progress(std::string_view what, std::size_t done, std::size_t total) = 0;
};

class SilentFeedback : public Feedback {
  public:
    void prompt(std::string_view) override {}
    void status(std::string_view) override {}
    void progress(std::string_view, std::size_t, std::size_t) override {}
};

}  // namespace accelcal
