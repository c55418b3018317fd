// regular_file.h: opening a file that must be a regular file, the one way every input is opened. The open
// uses O_NONBLOCK, so a FIFO with no writer or a terminal never blocks us, and the kind is checked with
// fstat on the descriptor that was opened, so a name swapped between a check and the open cannot slip a
// device or a pipe in. Nothing checks a name first and opens it afterwards.
#pragma once

#include <cstdint>
#include <string>

#include <sys/stat.h>

#include "error/error.h"

namespace qv {

// "a directory", "a FIFO (named pipe)", "a character device", ... for st_mode.
const char* file_type_name(mode_t mode);

// A read-only descriptor (close-on-exec, blocking again after the check) of the regular file at `path`,
// with its fstat in *info; or a bad_input error ("cannot open: No such file or directory", "is a
// directory, not a regular file"). The error does not name the file; the caller does.
Expected<int> open_regular_file(const std::string& path, struct stat* info);

// Checks the descriptor (already open, e.g. from openat2) is a regular file and leaves it blocking.
// Errors as above; the descriptor stays open either way.
Expected<void> check_regular_descriptor(int fd, struct stat* info);

// The whole regular file at `path`, opened once as above and read within `max_bytes` (its fstat size is
// checked before the first read and the bytes again while reading: files in /proc report size 0). Errors
// as open_regular_file's, or "is larger than N bytes", without the path.
Expected<std::string> read_bounded_file(const std::string& path, std::uint64_t max_bytes);

// Whether `path` names a regular file (after symlinks) now: for choosing among candidate paths only; the
// chosen one is then opened by a function above, which checks again on its descriptor.
bool names_regular_file(const std::string& path);

// read() until `size` bytes or end of file, retrying on EINTR. Returns the bytes read, or -1 (errno set).
long long read_fully(int fd, void* data, unsigned long long size);

}  // namespace qv
