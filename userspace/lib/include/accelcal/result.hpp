// Errors a user can cause travel as values; g++ 12 has no std::expected, so this is ours.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace accelcal {

enum class ErrorKind {
    usage,      // bad arguments or input files
    device,     // the device or its context failed
    procedure,  // the board moved, showed the wrong face, timed out, was interrupted
    range,      // the correction does not fit the offset register
    store,      // the calibration store is unusable
};

struct Error {
    ErrorKind kind;
    std::string message;
};

inline Error make_error(ErrorKind kind, std::string message) {
    return Error{kind, std::move(message)};
}

template <typename T>
class [[nodiscard]] Result {
  public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(state_); }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<T>(state_); }
    const T& value() const& { return std::get<T>(state_); }
    T&& value() && { return std::get<T>(std::move(state_)); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    const Error& error() const { return std::get<Error>(state_); }

  private:
    std::variant<T, Error> state_;
};

template <>
class [[nodiscard]] Result<void> {
  public:
    Result() = default;
    Result(Error error) : error_(std::move(error)), failed_(true) {}

    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const Error& error() const { return error_; }

  private:
    Error error_{ErrorKind::usage, {}};
    bool failed_ = false;
};

inline Result<void> success() {
    return {};
}

}  // namespace accelcal
