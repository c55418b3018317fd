#include "fileio/atomic_file_set.h"

namespace qv {

Expected<void> AtomicFileSet::add(const std::string& path, std::string_view bytes, const std::string& what) {
  auto file = std::make_unique<AtomicFile>();
  if (Expected<void> opened = file->open(path, what); !opened) return opened;
  file->write(bytes.data(), bytes.size());
  // Closed now: a sequence of a thousand pictures holds a thousand temporaries, not descriptors.
  if (Expected<void> finished = file->finish_writing(); !finished) return finished;
  files_.push_back(std::move(file));
  return {};
}

Expected<void> AtomicFileSet::commit() {
  std::vector<std::unique_ptr<AtomicFile>> files = std::move(files_);
  files_.clear();
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (Expected<void> committed = files[i]->commit(); !committed) {
      if (i == 0) return committed;
      return fail_with_prefix(
          std::to_string(i) + " of " + std::to_string(files.size()) + " files were replaced before this one failed: ",
          committed.error());
    }
  }
  return {};
}

}  // namespace qv
