// new_file.h: a file that must not replace any other, under a name chosen here: FOLDER/STEM.EXT, or
// STEM-2.EXT, STEM-3.EXT, ... the first name no file has. Each name is taken with ExistingFile::keep
// (renameat2's RENAME_NOREPLACE), so two writers in the same second, in one process or two, get two files.
#pragma once

#include <string>
#include <string_view>

#include "error/error.h"

namespace qv {

// Writes `bytes` atomically under the first free name (the folder is made as needed, mode 0777 before
// the umask) and returns the path written; errors as AtomicFile's, `what` naming the kind of file.
Expected<std::string> write_new_file(const std::string& folder, const std::string& stem, const std::string& extension,
                                     std::string_view bytes, const std::string& what);

}  // namespace qv
