#include "fileio/regular_file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace qv {

const char* file_type_name(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

Expected<void> check_regular_descriptor(int fd, struct stat* info) {
  if (::fstat(fd, info) != 0) return fail(ErrorKind::bad_input, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(info->st_mode))
    return fail(ErrorKind::bad_input, std::string("is ") + file_type_name(info->st_mode) + ", not a regular file");
  // Regular files ignore O_NONBLOCK, but clear it so nothing downstream sees EAGAIN on a slow filesystem.
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0 && (flags & O_NONBLOCK)) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return {};
}

Expected<int> open_regular_file(const std::string& path, struct stat* info) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return fail(ErrorKind::bad_input, std::string("cannot open: ") + std::strerror(errno));
  if (Expected<void> regular = check_regular_descriptor(fd, info); !regular) {
    ::close(fd);
    return fail(regular.error());
  }
  return fd;
}

Expected<std::string> read_bounded_file(const std::string& path, std::uint64_t max_bytes) {
  struct stat info {};
  const Expected<int> opened = open_regular_file(path, &info);
  if (!opened) return fail(opened.error());
  const int fd = *opened;
  const std::string too_large = "is larger than " + std::to_string(max_bytes) + " bytes";
  if (static_cast<std::uint64_t>(info.st_size) > max_bytes) {
    ::close(fd);
    return fail(ErrorKind::bad_input, too_large);
  }
  std::string bytes;
  char chunk[64 * 1024];
  while (true) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int why = errno;
      ::close(fd);
      return fail(ErrorKind::bad_input, std::string("read failed: ") + std::strerror(why));
    }
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > max_bytes) {
      ::close(fd);
      return fail(ErrorKind::bad_input, too_large);
    }
    bytes.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return bytes;
}

bool names_regular_file(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

long long read_fully(int fd, void* data, unsigned long long size) {
  unsigned long long done = 0;
  auto* bytes = static_cast<unsigned char*>(data);
  while (done < size) {
    const unsigned long long chunk = size - done < (1ull << 30) ? size - done : (1ull << 30);
    const ssize_t n = ::read(fd, bytes + done, chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return -1;
    if (n == 0) break;
    done += static_cast<unsigned long long>(n);
  }
  return static_cast<long long>(done);
}

}  // namespace qv
