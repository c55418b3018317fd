#include "fileio/atomic_file.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fileio/regular_file.h"
#include "text/printable.h"

namespace qv {
namespace {

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string cannot_write(const std::string& path, const std::string& why, const std::string& what = "") {
  return "cannot write " + (what.empty() ? "" : what + " ") + quoted_printable(path) + ": " + why;
}

// --- Temporaries to remove when a signal ends the process mid-write ---
// Fixed slots of fixed size: the handler may only touch memory that needs no allocation or lock.
constexpr int kSlots = 16;
struct Slot {
  std::atomic<bool> used{false};
  char path[PATH_MAX];
};
std::array<Slot, kSlots> g_slots;
std::atomic<bool> g_handlers_installed{false};
constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM};
// A write past `ulimit -f` and a write into a closed pipe fail with EFBIG and EPIPE instead of killing.
constexpr int kIgnoredSignals[] = {SIGXFSZ, SIGPIPE};

extern "C" void remove_temporaries_and_reraise(int signal_number) {
  for (Slot& slot : g_slots)
    if (slot.used.load()) ::unlink(slot.path);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// Only where nobody else handles the signal: a host with its own handler (or one that ignores it) keeps it.
bool unhandled(int s) {
  struct sigaction current {};
  return ::sigaction(s, nullptr, &current) == 0 && !(current.sa_flags & SA_SIGINFO) && current.sa_handler == SIG_DFL;
}

std::atomic<unsigned> g_counter{0};

// "cannot write 'x': ..." from check_output_path as "cannot write PNG 'x': ..." when `what` is given.
Error naming_what(Error error, const std::string& what) {
  const std::string lead = "cannot write";
  if (!what.empty() && error.message.compare(0, lead.size(), lead) == 0)
    error.message = lead + " " + what + error.message.substr(lead.size());
  return error;
}

// The new name taken without replacing a file: renameat2 where the filesystem has it, else a hard link.
int rename_without_replacing(const char* from, const char* to) {
  if (::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS) return -1;
  if (::link(from, to) != 0) return -1;
  ::unlink(from);
  return 0;
}

}  // namespace

void install_write_signal_handling() {
  if (g_handlers_installed.exchange(true)) return;
  for (int s : kIgnoredSignals)
    if (unhandled(s)) std::signal(s, SIG_IGN);
  for (int s : kCleanupSignals) {
    if (!unhandled(s)) continue;
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
}

sigset_t cleanup_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : kCleanupSignals) sigaddset(&set, s);
  return set;
}

int register_temporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  install_write_signal_handling();
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_slots[i].used.load() || !g_slots[i].used.compare_exchange_strong(expected, true)) continue;
    // The handler reads the path only after `used` is set; an interrupted copy unlinks a prefix, harmless
    // because no file of ours is named by a prefix of a temporary's name.
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    return i;
  }
  return -1;  // more than kSlots writes at once: the write still works, only without signal cleanup
}

void unregister_temporary(int slot) {
  if (slot >= 0) g_slots[slot].used.store(false);
}

std::string sibling_temporary_name(const std::string& path, const char* tag) {
  const std::string folder = folder_of(path);
  const std::string suffix =
      "." + std::string(tag) + "-" + std::to_string(::getpid()) + "-" + std::to_string(g_counter.fetch_add(1));
  std::string name = name_of(path);
  const std::size_t room = NAME_MAX - 1 - suffix.size();  // 1 for the leading '.'
  if (name.size() > room) {
    std::size_t cut = room;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    name.resize(cut);
  }
  return (folder == "/" ? "" : folder) + "/." + name + suffix;
}

Expected<std::string> check_output_path(const std::string& path) {
  const auto refuse = [](const std::string& message) { return fail(ErrorKind::cannot_write, message); };
  if (path.empty()) return refuse("the output path is empty");
  struct stat link_info {};
  if (::lstat(path.c_str(), &link_info) != 0) {
    if (errno != ENOENT) return refuse(cannot_write(path, std::strerror(errno)));
    const std::string folder = folder_of(path);
    struct stat folder_info {};
    if (::stat(folder.c_str(), &folder_info) != 0 || !S_ISDIR(folder_info.st_mode))
      return refuse(cannot_write(path, "folder " + quoted_printable(folder) + " does not exist"));
    return path;
  }
  std::string resolved = path;
  struct stat info = link_info;
  if (S_ISLNK(link_info.st_mode)) {
    if (::stat(path.c_str(), &info) != 0)
      return refuse(cannot_write(path, "it is a symbolic link to nothing (" + std::string(std::strerror(errno)) + ")"));
    char* real = ::realpath(path.c_str(), nullptr);
    if (!real) return refuse(cannot_write(path, std::strerror(errno)));
    resolved = real;
    std::free(real);
  }
  if (!S_ISREG(info.st_mode)) {
    return refuse(cannot_write(path, std::string("it is ") + (S_ISLNK(link_info.st_mode) ? "a symbolic link to " : "") +
                                         file_type_name(info.st_mode) +
                                         ", not a regular file; refusing to replace it"));
  }
  return resolved;
}

AtomicFile::~AtomicFile() { abandon(); }

void AtomicFile::abandon() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  finished_ = false;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
  unregister_temporary(slot_);
  slot_ = -1;
}

Expected<void> AtomicFile::give_up(const std::string& why) {
  abandon();
  return fail(ErrorKind::cannot_write,
              cannot_write(path_, why + (name_taken_ ? "" : "; the existing file is unchanged"), what_));
}

Expected<void> AtomicFile::open(const std::string& path, const std::string& what, ExistingFile existing) {
  abandon();
  path_ = path;
  what_ = what;
  existing_ = existing;
  write_errno_ = 0;
  name_taken_ = false;
  install_write_signal_handling();
  struct stat taken {};
  if (existing == ExistingFile::keep && ::lstat(path.c_str(), &taken) == 0) {
    name_taken_ = true;
    return fail(ErrorKind::cannot_write, cannot_write(path, "a file of that name exists", what));
  }
  Expected<std::string> target = check_output_path(path);
  if (!target) return fail(naming_what(std::move(target.error()), what));
  target_ = std::move(*target);
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temp_ = sibling_temporary_name(target_, "tmp");
    // 0666 and the umask, as any new file; an existing target's own permissions are copied below.
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd_ < 0 && errno != EEXIST) break;
  }
  if (fd_ < 0) {
    const int why = errno;
    temp_.clear();
    return fail(ErrorKind::cannot_write,
                cannot_write(path,
                             std::string("cannot create a temporary file in ") + quoted_printable(folder_of(target_)) +
                                 " (" + std::strerror(why) + ")",
                             what));
  }
  slot_ = register_temporary(temp_);
  struct stat existing_info {};
  if (::stat(target_.c_str(), &existing_info) == 0) ::fchmod(fd_, existing_info.st_mode & 07777);
  return {};
}

bool AtomicFile::write(const void* data, std::size_t size) {
  if (fd_ < 0 || write_errno_) return false;
  const auto* bytes = static_cast<const unsigned char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      write_errno_ = n < 0 ? errno : ENOSPC;
      return false;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

Expected<void> AtomicFile::finish_writing() {
  if (finished_) return {};
  if (fd_ < 0) return fail(ErrorKind::cannot_write, cannot_write(path_, "the file was not opened", what_));
  if (write_errno_) return give_up(std::strerror(write_errno_));
  if (::fsync(fd_) != 0) return give_up(std::string("fsync failed: ") + std::strerror(errno));
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) return give_up(std::string("close failed: ") + std::strerror(errno));
  finished_ = true;
  return {};
}

Expected<void> AtomicFile::place() {
  if (!finished_) return fail(ErrorKind::cannot_write, cannot_write(path_, "the file was not finished", what_));
  // Checked again just before the rename: the target may have become a directory or a FIFO meanwhile.
  if (Expected<std::string> target_now = check_output_path(path_); !target_now) {
    abandon();
    return fail(naming_what(std::move(target_now.error()), what_));
  }
  const bool keep = existing_ == ExistingFile::keep;
  if ((keep ? rename_without_replacing(temp_.c_str(), target_.c_str()) : ::rename(temp_.c_str(), target_.c_str())) !=
      0) {
    const int why = errno;
    name_taken_ = keep && why == EEXIST;
    return give_up(name_taken_ ? "a file of that name appeared" : std::string("rename failed: ") + std::strerror(why));
  }
  temp_.clear();
  finished_ = false;
  unregister_temporary(slot_);
  slot_ = -1;
  // The rename is durable only once the folder is on disk too.
  const int folder = ::open(folder_of(target_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder >= 0) {
    ::fsync(folder);
    ::close(folder);
  }
  return {};
}

Expected<void> AtomicFile::commit() {
  if (Expected<void> finished = finish_writing(); !finished) return finished;
  return place();
}

Expected<void> write_file_atomically(const std::string& path, std::string_view bytes, const std::string& what) {
  AtomicFile file;
  if (Expected<void> opened = file.open(path, what); !opened) return opened;
  file.write(bytes.data(), bytes.size());
  return file.commit();
}

}  // namespace qv
