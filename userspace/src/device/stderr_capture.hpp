// Holds back what a library call prints on stderr, so repeated messages can be dropped.
#pragma once

#include <cstdio>
#include <set>
#include <string>

namespace accelcal {

// From construction to finish() (or destruction), stderr goes to a temporary file.
class StderrCapture {
  public:
    StderrCapture();
    StderrCapture(const StderrCapture&) = delete;
    StderrCapture& operator=(const StderrCapture&) = delete;
    ~StderrCapture();

    // Restores stderr and returns what was written meanwhile.
    std::string finish();

  private:
    std::FILE* sink_ = nullptr;
    int saved_stderr_ = -1;
};

// Writes to stderr the lines of `text` not in `seen`, and adds them to it.
void pass_on_new_lines(const std::string& text, std::set<std::string>& seen);

}  // namespace accelcal
