#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace vellum {

/// What went wrong, coarsely; the message says the rest.
enum class ErrorCode {
    kIo,           ///< A file could not be opened, read or written.
    kParse,        ///< A document, path string or attribute value is malformed.
    kUnsupported,  ///< The input is valid but needs a feature this build lacks.
    kLimit,        ///< The input exceeds a documented resource limit.
    kFont,         ///< A font could not be loaded or used.
    kGl,           ///< The GL context or a GL call failed.
    kInvalid,      ///< An argument is out of its documented range.
};

/// An error: a code plus a human-readable message (no trailing newline).
struct Error {
    ErrorCode code = ErrorCode::kInvalid;
    std::string message;
};

/// Every error in Vellum is made here, so a debugger can break on one function (as Cairo's
/// `_cairo_error`).
[[nodiscard]] Error make_error(ErrorCode code, std::string message);

/// A value or an error. The library never throws; fallible calls return this.
template <typename T>
class [[nodiscard]] Result {
  public:
    Result(T value) : storage_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
    Result(Error error) : storage_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

    /// True when the result holds a value.
    bool ok() const { return storage_.index() == 0; }
    explicit operator bool() const { return ok(); }

    /// The value; only valid when ok().
    T& value() & {
        assert(ok());
        return std::get<0>(storage_);
    }
    const T& value() const& {
        assert(ok());
        return std::get<0>(storage_);
    }
    T&& value() && {
        assert(ok());
        return std::get<0>(std::move(storage_));
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    /// The error; only valid when !ok().
    const Error& error() const {
        assert(!ok());
        return std::get<1>(storage_);
    }

  private:
    std::variant<T, Error> storage_;
};

/// The result of an operation with no value.
struct Ok {};
using Status = Result<Ok>;

inline Error make_error(ErrorCode code, std::string message) {
    return Error{code, std::move(message)};
}

}  // namespace vellum
