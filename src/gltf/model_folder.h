// model_folder.h: the files a model may read. A URI in a glTF file is a relative reference (RFC 3986)
// that may be percent-encoded and UTF-8; it may name only a regular file whose canonical path (symlinks
// and `..` resolved) lies under the canonical folder of the model file. Absolute paths, `file:`,
// `http:` and every other scheme are refused, so a downloaded model cannot read ~/.ssh or the network.
// Data URIs are not files and are handled by the caller. No tinygltf here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace qv {

// "%20" -> " ", "%C3%A9" -> "é". Returns false (and leaves *out unspecified) on a malformed escape or
// an encoded NUL.
bool percent_decode(const std::string& text, std::string* out);

// True for "data:..." URIs.
bool is_data_uri(const std::string& uri);

// The size of a regular file, or false.
bool regular_file_size(const std::string& path, std::uint64_t* size);

// Reads a whole regular file of at most max_bytes. The error names the file.
bool read_regular_file(const std::string& path, std::uint64_t max_bytes, std::vector<std::uint8_t>* out,
                       std::string* error);

class ModelFolder {
 public:
  // `folder` empty: a model from memory, which may read no file at all.
  explicit ModelFolder(const std::string& folder);

  const std::string& canonical() const { return canonical_; }

  // The canonical path of `uri` (as written in the file, still percent-encoded), or false with a
  // sentence why: "absolute paths are refused", "leaves the model's folder", "file not found", ...
  bool resolve_uri(const std::string& uri, std::string* path, std::string* error) const;

  // Canonicalises an already-joined path (tinygltf's callbacks hand us folder + "/" + decoded URI) and
  // checks it is a regular file under the folder.
  bool contains(const std::string& joined_path, std::string* canonical_path, std::string* error) const;

 private:
  std::string canonical_;  // no trailing slash; empty when there is no folder
};

}  // namespace qv
