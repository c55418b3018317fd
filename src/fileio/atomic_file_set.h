// atomic_file_set.h: the outputs of one command committed together (a PNG with its STATE.json, a
// recording with its screenshot, a picture sequence). Each output is written in full to its own temporary
// beside its target (AtomicFile: created O_EXCL, fsynced, closed, so a thousand pictures hold no
// descriptor each); only when all of them are complete are they renamed over their targets in the order
// they were added, with the cleanup signals blocked, while each existing target is kept under a hard
// link until every rename succeeded, so a rename that fails after others (a target replaced by a
// directory meanwhile) puts the earlier targets back. A failure leaves every target as it was. Signal
// cleanup (atomic_file.h) covers the first 16 temporaries held at once.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fileio/atomic_file.h"

namespace qv {

class AtomicFileSet {
 public:
  // Writes `bytes` to a new temporary for `path` (checked as AtomicFile::open checks), finished and
  // closed; nothing is placed yet. `what` names the kind of file in messages ("PNG"). On an error nothing
  // of the set is placed; the caller drops it.
  Expected<void> add(const std::string& path, std::string_view bytes, const std::string& what = "");
  // Places every temporary, or none (the error is the rename's that failed). The set is empty afterwards.
  Expected<void> commit();
  // Removes every temporary; no target changes.
  void abandon() { files_.clear(); }
  std::size_t size() const { return files_.size(); }

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

}  // namespace qv
