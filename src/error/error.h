// error.h: the one result type of every fallible call in quatview: Expected<T> is a T, or an Error that
// says in one sentence what is wrong and, in its kind, which exit code the command line gives for it
// (README: 1 no display or OpenGL, 2 bad arguments or input, 3 output not written; 4, a
// comparison that differs, is not an error). It is
// tl::expected (Debian's libexpected-dev), the proposal that became C++23's std::expected, so the same
// code reads the same once the project moves to C++23.
#pragma once

#include <string>
#include <utility>

#include <tl/expected.hpp>

namespace qv {

enum class ErrorKind {
  bad_input,     // a malformed argument, model, script or file name: exit code 2
  cannot_write,  // an output that could not be written (the existing file is unchanged): exit code 3
  no_display,    // no display, no OpenGL context, no OSMesa: exit code 1
};

struct Error {
  ErrorKind kind = ErrorKind::bad_input;
  std::string message;  // one sentence, no trailing newline; names the file or argument it is about
};

template <class T>
using Expected = tl::expected<T, Error>;

// `return fail(ErrorKind::cannot_write, "cannot write 'x.png': ...");` from a function returning Expected.
inline tl::unexpected<Error> fail(ErrorKind kind, std::string message) {
  return tl::unexpected<Error>(Error{kind, std::move(message)});
}
inline tl::unexpected<Error> fail(Error error) { return tl::unexpected<Error>(std::move(error)); }

// The same error with `prefix` before its sentence: a caller adds the file a lower layer did not name.
inline tl::unexpected<Error> fail_with_prefix(const std::string& prefix, Error error) {
  error.message = prefix + error.message;
  return tl::unexpected<Error>(std::move(error));
}

// The exit code of a comparison that ran and found a difference (`quatview compare`, `render --reference`,
// `--reference-trace`): not an error, the answer "differs"; 2 stays bad input (a missing reference).
constexpr int kExitCodeDiffers = 4;

// The process exit code for an error of this kind (0 is success, never an error's).
constexpr int exit_code_of(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::no_display: return 1;
    case ErrorKind::bad_input: return 2;
    case ErrorKind::cannot_write: return 3;
  }
  return 2;
}

}  // namespace qv
