// atomic_file.h: every file quatview writes goes through here. The bytes go to a temporary file in the
// target's folder (".NAME.tmp-PID-N", created O_EXCL with the target's permissions), which is flushed and
// fsynced and then renamed over the target, so a reader sees the old file or the complete new one, never
// a half; parallel writers each leave a complete file (the last rename wins). On any failure the target
// is left as it was and the temporary is removed, also when SIGINT, SIGTERM or SIGHUP arrives mid-write.
// A target that is not a regular file (a directory, FIFO, device or socket, or a symlink to one, or a
// dangling symlink) is refused before anything is created; a symlink to a regular file is followed, and
// its target replaced, so the link stays a link. Errors are one sentence naming the file.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "error/error.h"

namespace qv {

// Checks that `path` may be written: it does not exist and its folder does, or it is (a symlink to) a
// regular file. Returns the file to replace: `path`, or the regular file a symlink points to. Callers
// check early, before slow work, with this; AtomicFile checks again. Errors are ErrorKind::cannot_write.
Expected<std::string> check_output_path(const std::string& path);

class AtomicFile {
 public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // abandons (removes the temporary) unless commit() succeeded

  // Checks the target and creates the temporary. `what` names the kind of file in messages
  // ("cannot write PNG 'x.png': ..."); may be empty.
  Expected<void> open(const std::string& path, const std::string& what = "");
  // Appends bytes to the temporary; a failure is remembered and reported by commit().
  bool write(const void* data, std::size_t size);
  // fsync and close the temporary, which stays until commit() or abandon(): a set of outputs
  // (atomic_file_set.h) keeps many temporaries without a descriptor each. Reports a failed write (and
  // then removes the temporary).
  Expected<void> finish_writing();
  // finish_writing unless done, rename over the target, fsync of the folder. On an error the target is
  // unchanged and the temporary gone.
  Expected<void> commit();
  // Removes the temporary; the target is unchanged.
  void abandon();

 private:
  int fd_ = -1;
  int slot_ = -1;  // in the signal-cleanup registry
  int write_errno_ = 0;
  std::string path_;  // as the caller named it, for messages
  std::string what_;
  std::string target_;  // the file replaced
  std::string temp_;
};

// AtomicFile in one call.
Expected<void> write_file_atomically(const std::string& path, std::string_view bytes, const std::string& what = "");

}  // namespace qv
