// atomic_file.h: every file quatview writes goes through here. The bytes go to a temporary file in the
// target's folder (".NAME.tmp-PID-N", NAME cut so that the temporary's name stays within NAME_MAX; created
// O_EXCL with the target's permissions), which is flushed and fsynced and then renamed over the target, so
// a reader sees the old file or the complete new one, never a half; parallel writers each leave a complete
// file (the last rename wins). On any failure the target is left as it was and the temporary is removed,
// also when SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2 or SIGALRM arrives mid-write; SIGXFSZ and
// SIGPIPE are ignored from the first write on, so a file-size limit or a closed pipe is a failed write
// (exit 3), not a death that leaves the temporary. A target that is not a regular file (a directory, FIFO,
// device or socket, or a symlink to one, or a dangling symlink) is refused before anything is created; a
// symlink to a regular file is followed, and its target replaced, so the link stays a link. Errors are
// one sentence naming the file. Several files committed together: atomic_file_set.h.
#pragma once

#include <csignal>
#include <cstddef>
#include <string>
#include <string_view>

#include "error/error.h"

namespace qv {

// Checks that `path` may be written: it does not exist and its folder does, or it is (a symlink to) a
// regular file. Returns the file to replace: `path`, or the regular file a symlink points to. Callers
// check early, before slow work, with this; AtomicFile checks again. Errors are ErrorKind::cannot_write.
Expected<std::string> check_output_path(const std::string& path);

// What a commit does to a file already at the target: replace it, or keep it and fail (a new file only:
// the name is taken with renameat2's RENAME_NOREPLACE, or link(), which never replace a file).
enum class ExistingFile { replace, keep };

// Ignores SIGXFSZ and SIGPIPE where nobody handles them (a write then fails with EFBIG or EPIPE and is
// reported), and removes the temporaries on the signals above. Called by the first open; main calls it
// first thing, so standard output is covered before any file is written.
void install_write_signal_handling();

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // abandons (removes the temporary) unless commit() succeeded

  // Checks the target and creates the temporary. `what` names the kind of file in messages
  // ("cannot write PNG 'x.png': ..."); may be empty.
  Expected<void> open(const std::string& path, const std::string& what = "",
                      ExistingFile existing = ExistingFile::replace);
  // Appends bytes to the temporary; a failure is remembered and reported by commit().
  bool write(const void* data, std::size_t size);
  // fsync and close the temporary, which stays until commit(), place() or abandon(): a set of outputs
  // (atomic_file_set.h) keeps many temporaries without a descriptor each. Reports a failed write (and
  // then removes the temporary).
  Expected<void> finish_writing();
  // Checks the target again (it may have become a directory or a FIFO meanwhile), renames the finished
  // temporary over it and fsyncs the folder.
  Expected<void> place();
  // finish_writing() unless done, then place(): on an error the target is unchanged and the temporary gone.
  Expected<void> commit();
  // Removes the temporary; the target is unchanged.
  void abandon();
  // With ExistingFile::keep: the last open() or place() failed because a file already had the name.
  bool name_taken() const { return name_taken_; }
  // The file replaced (after symlinks), once open() succeeded.
  const std::string& target() const { return target_; }

 private:
  Expected<void> give_up(const std::string& why);

  int fd_ = -1;
  int slot_ = -1;  // in the signal-cleanup registry
  int write_errno_ = 0;
  bool finished_ = false;
  bool name_taken_ = false;
  ExistingFile existing_ = ExistingFile::replace;
  std::string path_;  // as the caller named it, for messages
  std::string what_;
  std::string target_;  // the file replaced
  std::string temp_;
};

// AtomicFile in one call.
Expected<void> write_file_atomically(const std::string& path, std::string_view bytes, const std::string& what = "");

// --- Shared with atomic_file_set.cpp ---

// ".NAME.TAG-PID-N" beside `path` (N from a process-wide counter), NAME cut at a character boundary so
// that the name fits NAME_MAX: a 255-byte target still gets a temporary.
std::string sibling_temporary_name(const std::string& path, const char* tag);
// The signal-cleanup registry: a slot for a file to unlink if a signal ends the process (-1: none free).
int register_temporary(const std::string& path);
void unregister_temporary(int slot);
// The signals whose arrival removes the registered files, as a set (blocked around a set's renames).
sigset_t cleanup_signals();

}  // namespace qv
