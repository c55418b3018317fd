#include "fileio/atomic_file_set.h"

#include <csignal>

#include <sys/stat.h>
#include <unistd.h>

namespace qv {
namespace {

// An existing target's old file, kept under a second name while the set is placed.
struct Backup {
  bool existed = false;  // false: undoing the target's rename removes it
  std::string path;      // the old file's second name; empty when it could not be kept
  int slot = -1;
};

Backup keep_old_file(const std::string& target) {
  Backup backup;
  struct stat info {};
  if (::lstat(target.c_str(), &info) != 0) return backup;
  backup.existed = true;
  const std::string name = sibling_temporary_name(target, "old");
  // Without hard links (vfat) the old file cannot be kept: the set is then placed file by file.
  if (::link(target.c_str(), name.c_str()) == 0) {
    backup.path = name;
    backup.slot = register_temporary(name);
  }
  return backup;
}

void drop(Backup& backup) {
  if (!backup.path.empty()) ::unlink(backup.path.c_str());
  unregister_temporary(backup.slot);
  backup = Backup{};
}

}  // namespace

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
  // A signal between two renames would leave half the set placed: it waits until the set is placed or
  // put back (the handler then removes what is left of the temporaries).
  const sigset_t blocked = cleanup_signals();
  sigset_t previous;
  ::pthread_sigmask(SIG_BLOCK, &blocked, &previous);
  std::vector<Backup> backups;
  for (auto& file : files_) backups.push_back(keep_old_file(file->target()));
  Expected<void> result;
  std::size_t placed = 0;
  for (; placed < files_.size(); ++placed) {
    result = files_[placed]->place();
    if (!result) break;
  }
  if (!result) {
    for (std::size_t i = 0; i < placed; ++i) {
      const std::string& target = files_[i]->target();
      if (!backups[i].existed)
        ::unlink(target.c_str());
      else if (!backups[i].path.empty() && ::rename(backups[i].path.c_str(), target.c_str()) == 0)
        backups[i].path.clear();
    }
  }
  for (Backup& backup : backups) drop(backup);
  abandon();
  ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return result;
}

}  // namespace qv
