// model_folder.h: the files a model may read. A URI in a glTF file is a relative reference (RFC 3986)
// that may be percent-encoded and UTF-8; it may name only a regular file beneath the folder of the model
// file. The folder is opened once, first, and the model file itself is opened relative to it, so a folder
// renamed or exchanged (renameat2 RENAME_EXCHANGE) during the load cannot pair the model with another
// folder's files. Every file is opened relative to that descriptor with no symlink
// or `..` leaving it: openat2() with RESOLVE_BENEATH where the kernel has it (Linux 5.6+), else one
// component at a time with O_NOFOLLOW (then no symlink is followed at all). Every check (regular file,
// size) is made with fstat on the descriptor that is then read, so swapping a name for a symlink between
// a check and the read cannot reach outside. Absolute paths, `file:`, `http:` and every other scheme are
// refused, so a downloaded model cannot read ~/.ssh or the network. Data URIs are not files and are
// handled by the caller. No tinygltf here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "error/error.h"

namespace qv {

// "%20" -> " ", "%C3%A9" -> "é". Returns false (and leaves *out unspecified) on a malformed escape or
// an encoded NUL.
bool percent_decode(const std::string& text, std::string* out);

// True for "data:..." URIs.
bool is_data_uri(const std::string& uri);

// A model file's bytes. A default-initialised array, not a vector: a vector would zero-fill all of it
// (a memset and a first touch of every page) just before read() overwrites it.
struct FileBytes {
  std::unique_ptr<std::uint8_t[]> data;
  std::size_t size = 0;
};

class ModelFolder {
 public:
  // `folder` empty: a model from memory, which may read no file at all.
  explicit ModelFolder(const std::string& folder);
  ~ModelFolder();
  ModelFolder(const ModelFolder&) = delete;
  ModelFolder& operator=(const ModelFolder&) = delete;

  // The folder's absolute path as its descriptor names it now (for tinygltf's joined paths and messages;
  // files are opened by the descriptor, never by this name).
  const std::string& canonical() const { return canonical_; }

  // Reads the model file `name` (one path component, "" for the folder itself; a symlink there is
  // followed, as the user named it) relative to the folder's descriptor, at most max_bytes. The error
  // does not name the file: "cannot open: No such file or directory", "is a FIFO (named pipe), not a
  // regular file".
  Expected<FileBytes> read_model_file(const std::string& name, std::uint64_t max_bytes) const;

  // The decoded path of `uri` (as written in the file, still percent-encoded) relative to the folder,
  // or an error saying why: "absolute paths are refused", "the URI scheme 'file:' is refused", ...
  // Touches no file.
  Expected<std::string> resolve_uri(const std::string& uri) const;

  // The size of the regular file at `relative` beneath the folder, or an error saying why ("leaves the
  // model's folder", "file not found", "is a FIFO (named pipe), not a regular file").
  Expected<std::uint64_t> file_size(const std::string& relative) const;

  // Reads the regular file at `relative` beneath the folder, at most max_bytes.
  Expected<std::vector<std::uint8_t>> read_file(const std::string& relative, std::uint64_t max_bytes) const;

  // tinygltf's callbacks hand us canonical() + "/" + decoded URI: the part after the folder.
  Expected<std::string> relative_of(const std::string& joined_path) const;

  // resolve_uri then file_size: what a URI in the document names, and its size.
  Expected<std::uint64_t> size_of_uri(const std::string& uri) const;

 private:
  // A read-only descriptor of the regular file at `relative`, with its fstat.
  Expected<int> open_beneath(const std::string& relative, struct stat* info) const;

  std::string canonical_;  // no trailing slash; empty when there is no folder
  int fd_ = -1;            // the folder, O_PATH
  int open_errno_ = 0;     // why the folder did not open
};

}  // namespace qv
