#include "device/stderr_capture.hpp"

#include <unistd.h>

#include <cerrno>
#include <sstream>

namespace accelcal {

StderrCapture::StderrCapture() {
    std::fflush(stderr);
    sink_ = std::tmpfile();
    if (sink_ == nullptr) {
        return;
    }
    saved_stderr_ = ::dup(STDERR_FILENO);
    if (saved_stderr_ < 0 || ::dup2(::fileno(sink_), STDERR_FILENO) < 0) {
        // Without a capture the messages simply go through.
        if (saved_stderr_ >= 0) {
            ::close(saved_stderr_);
            saved_stderr_ = -1;
        }
        std::fclose(sink_);
        sink_ = nullptr;
    }
}

StderrCapture::~StderrCapture() {
    (void)finish();
}

std::string StderrCapture::finish() {
    if (sink_ == nullptr) {
        return {};
    }
    // The caller reads errno from the captured call after this.
    const int saved_errno = errno;
    std::fflush(stderr);
    ::dup2(saved_stderr_, STDERR_FILENO);
    ::close(saved_stderr_);
    saved_stderr_ = -1;
    std::string text;
    std::rewind(sink_);
    char chunk[512];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, sink_)) > 0) {
        text.append(chunk, n);
    }
    std::fclose(sink_);
    sink_ = nullptr;
    errno = saved_errno;
    return text;
}

void pass_on_new_lines(const std::string& text, std::set<std::string>& seen) {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        if (seen.insert(line).second) {
            std::fprintf(stderr, "%s\n", line.c_str());
        }
    }
}

}  // namespace accelcal
