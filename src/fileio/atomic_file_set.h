// atomic_file_set.h: several outputs committed together (a picture sequence; a failed comparison's
// picture, difference image and trace). Each file is written in full to its own temporary beside its
// target (AtomicFile: created O_EXCL, fsynced, closed), and only when every one is complete are they
// renamed over their targets, in the order they were added. So a failure while writing any of them (a
// full disk, a refused target, an interrupt) leaves every target as it was; only a rename that fails
// after others succeeded (a target replaced by a directory meanwhile) leaves the earlier ones renamed,
// and the error says how many. Signal cleanup (atomic_file.h) covers the first 16 temporaries held at once.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "error/error.h"
#include "fileio/atomic_file.h"

namespace qv {

class AtomicFileSet {
 public:
  // Writes `bytes` to a new temporary for `path` (checked as AtomicFile::open checks). `what` names the
  // kind of file in messages ("PNG"). On an error nothing of the set is renamed; the caller drops it.
  Expected<void> add(const std::string& path, std::string_view bytes, const std::string& what = "");
  // Renames every temporary over its target. Call once; the set is empty afterwards.
  Expected<void> commit();
  std::size_t size() const { return files_.size(); }

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;  // each removes its temporary unless committed
};

}  // namespace qv
