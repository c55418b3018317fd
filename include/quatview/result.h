// quatview/result.h: what a call that can fail on its input returns: a value, or one sentence that says
// what is wrong (for a user to read: it names the input, e.g. `bad rotation "axis:0,0,0:5": the axis has
// zero length`). Input a program made up is never an assertion or an exception, only a failed Result.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace qv {

template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit, so `return rotation;` works
  static Result failure(std::string error) {
    Result r;
    r.error_ = std::move(error);
    return r;
  }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  // The value; throws std::bad_optional_access when !ok() (a programmer's mistake: check ok() first).
  const T& value() const { return value_.value(); }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  // Empty when ok().
  const std::string& error() const { return error_; }

 private:
  Result() = default;
  std::optional<T> value_;
  std::string error_;
};

// A Result without a value: success, or the sentence.
class Status {
 public:
  static Status success() { return Status(); }
  static Status failure(std::string error) {
    Status s;
    s.ok_ = false;
    s.error_ = std::move(error);
    return s;
  }
  bool ok() const { return ok_; }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }

 private:
  Status() = default;
  bool ok_ = true;
  std::string error_;
};

}  // namespace qv
