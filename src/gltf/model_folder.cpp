#include "gltf/model_folder.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include "fileio/regular_file.h"

namespace qv {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The path of an open folder as the kernel names it now (/proc/self/fd), else realpath() of the name it
// was opened by; empty when neither works.
std::string canonical_path(int fd, const std::string& path) {
  char link[64], target[PATH_MAX + 1];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t length = ::readlink(link, target, PATH_MAX);
  if (length > 0 && target[0] == '/') return std::string(target, std::size_t(length));
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (!resolved) return {};
  std::string result(resolved);
  std::free(resolved);
  return result;
}

constexpr int kFileFlags = O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY;

std::string why_not_opened(int error_number) {
  switch (error_number) {
    case EXDEV: return "leaves the model's folder";
    case ELOOP: return "leaves the model's folder or is a symbolic link loop";
    case ENOENT: return "file not found";
    default: return std::string("cannot open: ") + std::strerror(error_number);
  }
}

// openat2 with RESOLVE_BENEATH: -1 with errno ENOSYS when the kernel lacks it (before 5.6, or seccomp).
int open_with_openat2(int folder, const std::string& relative) {
#ifdef SYS_openat2
  struct open_how how {};
  how.flags = kFileFlags;
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS;
  long fd;
  do fd = ::syscall(SYS_openat2, folder, relative.c_str(), &how, sizeof how);
  while (fd < 0 && errno == EAGAIN);
  return static_cast<int>(fd);
#else
  (void)folder;
  (void)relative;
  errno = ENOSYS;
  return -1;
#endif
}

// The fallback: every component opened with O_NOFOLLOW relative to the one before, `..` only back down
// to the folder itself. Stricter than openat2 (no symlink at all), never looser.
int open_component_by_component(int folder, const std::string& relative) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= relative.size()) {
    std::size_t slash = relative.find('/', start);
    if (slash == std::string::npos) slash = relative.size();
    const std::string part = relative.substr(start, slash - start);
    if (!part.empty() && part != ".") parts.push_back(part);
    start = slash + 1;
  }
  if (parts.empty()) {
    errno = EISDIR;
    return -1;
  }
  std::vector<int> chain{folder};  // descriptors from the folder down; chain[0] is not ours to close
  auto close_chain = [&]() {
    for (std::size_t i = 1; i < chain.size(); ++i) ::close(chain[i]);
  };
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i] == "..") {
      if (chain.size() == 1) {
        errno = EXDEV;
        return -1;
      }
      ::close(chain.back());
      chain.pop_back();
      continue;
    }
    const int next = ::openat(chain.back(), parts[i].c_str(), O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (next < 0) {
      const int saved = errno == ENOTDIR ? ELOOP : errno;  // a symlink to a folder fails as ENOTDIR
      close_chain();
      errno = saved;
      return -1;
    }
    chain.push_back(next);
  }
  if (parts.back() == "..") {
    close_chain();
    errno = EXDEV;
    return -1;
  }
  const int fd = ::openat(chain.back(), parts.back().c_str(), kFileFlags | O_NOFOLLOW);
  const int saved = errno;
  close_chain();
  errno = saved;
  return fd;
}

// Reads the whole regular file behind `fd` into `data` (room for info.st_size bytes, checked against
// max_bytes by the caller).
Expected<void> read_all(int fd, std::uint64_t size, std::uint8_t* data) {
  const long long got = read_fully(fd, data, size);
  if (got < 0 || static_cast<std::uint64_t>(got) != size) {
    return fail(ErrorKind::bad_input,
                got < 0 ? std::string("read failed: ") + std::strerror(errno)
                        : "read " + std::to_string(got) + " of " + std::to_string(size) + " bytes (the file shrank)");
  }
  return {};
}

Expected<std::uint64_t> size_within(const struct stat& info, std::uint64_t max_bytes) {
  const std::uint64_t size = static_cast<std::uint64_t>(info.st_size);
  if (size > max_bytes) {
    return fail(ErrorKind::bad_input,
                "is " + std::to_string(size) + " bytes, over the " + std::to_string(max_bytes) + "-byte cap");
  }
  return size;
}

Expected<std::vector<std::uint8_t>> read_descriptor(int fd, const struct stat& info, std::uint64_t max_bytes) {
  return size_within(info, max_bytes).and_then([&](std::uint64_t size) -> Expected<std::vector<std::uint8_t>> {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    if (Expected<void> read = read_all(fd, size, bytes.data()); !read) return fail(read.error());
    return bytes;
  });
}

}  // namespace

bool percent_decode(const std::string& text, std::string* out) {
  out->clear();
  out->reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out->push_back(text[i]);
      continue;
    }
    if (i + 2 >= text.size()) return false;
    const int high = hex_value(text[i + 1]);
    const int low = hex_value(text[i + 2]);
    if (high < 0 || low < 0) return false;
    const char decoded = static_cast<char>(high * 16 + low);
    if (decoded == '\0') return false;
    out->push_back(decoded);
    i += 2;
  }
  return true;
}

bool is_data_uri(const std::string& uri) { return uri.compare(0, 5, "data:") == 0; }

ModelFolder::ModelFolder(const std::string& folder) {
  if (folder.empty()) return;
  fd_ = ::open(folder.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  open_errno_ = errno;
  // The name is for tinygltf's joined paths and for messages; the descriptor is what files are opened by.
  if (fd_ >= 0) canonical_ = canonical_path(fd_, folder);
  if (canonical_.empty() && fd_ >= 0) {
    open_errno_ = errno;
    ::close(fd_);
    fd_ = -1;
  }
}

Expected<FileBytes> ModelFolder::read_model_file(const std::string& name, std::uint64_t max_bytes) const {
  if (fd_ < 0) return fail(ErrorKind::bad_input, std::string("cannot open its folder: ") + std::strerror(open_errno_));
  const int fd = ::openat(fd_, name.empty() ? "." : name.c_str(), kFileFlags);
  if (fd < 0) return fail(ErrorKind::bad_input, std::string("cannot open: ") + std::strerror(errno));
  struct stat info {};
  Expected<FileBytes> bytes =
      check_regular_descriptor(fd, &info)
          .and_then([&] { return size_within(info, max_bytes); })
          .and_then([&](std::uint64_t size) -> Expected<FileBytes> {
            FileBytes file{std::unique_ptr<std::uint8_t[]>(new std::uint8_t[size]), static_cast<std::size_t>(size)};
            if (Expected<void> read = read_all(fd, size, file.data.get()); !read) {
              return fail(read.error());
            }
            return file;
          });
  ::close(fd);
  return bytes;
}

ModelFolder::~ModelFolder() {
  if (fd_ >= 0) ::close(fd_);
}

Expected<int> ModelFolder::open_beneath(const std::string& relative, struct stat* info) const {
  if (fd_ < 0) return fail(ErrorKind::bad_input, "a model read from memory has no folder to read files from");
  if (relative.empty() || relative[0] == '/') return fail(ErrorKind::bad_input, "absolute paths are refused");
  int fd = open_with_openat2(fd_, relative);
  if (fd < 0 && (errno == ENOSYS || errno == EPERM)) fd = open_component_by_component(fd_, relative);
  if (fd < 0) return fail(ErrorKind::bad_input, why_not_opened(errno));
  if (Expected<void> regular = check_regular_descriptor(fd, info); !regular) {
    ::close(fd);
    return fail(regular.error());
  }
  return fd;
}

Expected<std::uint64_t> ModelFolder::file_size(const std::string& relative) const {
  struct stat info {};
  const Expected<int> fd = open_beneath(relative, &info);
  if (!fd) return fail(fd.error());
  ::close(*fd);
  return static_cast<std::uint64_t>(info.st_size);
}

Expected<std::vector<std::uint8_t>> ModelFolder::read_file(const std::string& relative, std::uint64_t max_bytes) const {
  struct stat info {};
  const Expected<int> fd = open_beneath(relative, &info);
  if (!fd) return fail(fd.error());
  Expected<std::vector<std::uint8_t>> bytes = read_descriptor(*fd, info, max_bytes);
  ::close(*fd);
  return bytes;
}

Expected<std::uint64_t> ModelFolder::size_of_uri(const std::string& uri) const {
  return resolve_uri(uri).and_then([this](const std::string& relative) { return file_size(relative); });
}

Expected<std::string> ModelFolder::relative_of(const std::string& joined_path) const {
  if (canonical_.empty()) {
    return fail(ErrorKind::bad_input, "a model read from memory has no folder to read files from");
  }
  // canonical_ may be "/" itself; otherwise require the separator so /models2 is not under /models.
  const std::string prefix = canonical_ == "/" ? canonical_ : canonical_ + "/";
  if (joined_path.compare(0, prefix.size(), prefix) != 0) {
    return fail(ErrorKind::bad_input, "leaves the model's folder");
  }
  return joined_path.substr(prefix.size());
}

Expected<std::string> ModelFolder::resolve_uri(const std::string& uri) const {
  if (uri.empty()) {
    return fail(ErrorKind::bad_input, "the URI is empty");
  }
  // A scheme is letters, digits, + - . before the first ':' and before any '/'.
  const size_t colon = uri.find(':');
  const size_t slash = uri.find('/');
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash) && colon > 0) {
    return fail(ErrorKind::bad_input, "the URI scheme '" + uri.substr(0, colon + 1) +
                                          "' is refused; only relative paths and data URIs are read");
  }
  std::string decoded;
  if (!percent_decode(uri, &decoded)) {
    return fail(ErrorKind::bad_input, "the URI has a malformed percent escape");
  }
  if (decoded.empty() || decoded[0] == '/' || decoded[0] == '\\') {
    return fail(ErrorKind::bad_input, "absolute paths are refused");
  }
  return decoded;
}

}  // namespace qv
