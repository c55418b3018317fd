// atomic_file_set.h: the outputs of one command committed together (a PNG with its STATE.json, a
// recording with its screenshot). Each output's temporary is written, fsynced and closed first
// (AtomicFile); only when all of them succeeded are they renamed into place, one after the other with
// the cleanup signals blocked, while each existing target is kept under a hard link until every rename
// succeeded, so a failed rename puts the earlier targets back. A failure leaves every target as it was.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fileio/atomic_file.h"

namespace qv {

class AtomicFileSet {
 public:
  // Opens one output and writes `bytes` to its temporary; nothing is placed yet. Errors as AtomicFile's.
  Expected<void> add(const std::string& path, std::string_view bytes, const std::string& what = "");
  // Finishes every temporary, then places them all, or none (the first error is returned).
  Expected<void> commit();
  // Removes every temporary; no target changes.
  void abandon() { files_.clear(); }

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

}  // namespace qv
