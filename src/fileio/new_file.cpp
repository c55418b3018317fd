#include "fileio/new_file.h"

#include "fileio/atomic_file.h"
#include "fileio/desktop_folders.h"

namespace qv {

Expected<std::string> write_new_file(const std::string& folder, const std::string& stem, const std::string& extension,
                                     std::string_view bytes, const std::string& what) {
  if (folder.empty()) return fail(ErrorKind::cannot_write, "cannot write " + what + ": no folder to write it to");
  if (Expected<void> made = make_folders(folder, 0777); !made) return fail(made.error());
  constexpr int kMaxTries = 10000;
  for (int n = 1; n <= kMaxTries; ++n) {
    const std::string path = folder + "/" + stem + (n > 1 ? "-" + std::to_string(n) : "") + extension;
    AtomicFile file;
    Expected<void> written = file.open(path, what, ExistingFile::keep);
    if (written) {
      file.write(bytes.data(), bytes.size());
      written = file.commit();
    }
    if (written) return path;
    if (!file.name_taken()) return fail(written.error());
  }
  return fail(ErrorKind::cannot_write, "cannot write " + what + ": " + std::to_string(kMaxTries) + " files named " +
                                           stem + "-N" + extension + " exist already");
}

}  // namespace qv
