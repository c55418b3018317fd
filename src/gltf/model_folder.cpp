#include "gltf/model_folder.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <sys/stat.h>

namespace qv {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// realpath() of an existing path, or empty.
std::string canonical_path(const std::string& path) {
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (!resolved) return {};
  std::string result(resolved);
  std::free(resolved);
  return result;
}

}  // namespace

bool percent_decode(const std::string& text, std::string* out) {
  out->clear();
  out->reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out->push_back(text[i]);
      continue;
    }
    if (i + 2 >= text.size()) return false;
    const int high = hex_value(text[i + 1]);
    const int low = hex_value(text[i + 2]);
    if (high < 0 || low < 0) return false;
    const char decoded = static_cast<char>(high * 16 + low);
    if (decoded == '\0') return false;
    out->push_back(decoded);
    i += 2;
  }
  return true;
}

bool is_data_uri(const std::string& uri) { return uri.compare(0, 5, "data:") == 0; }

bool regular_file_size(const std::string& path, std::uint64_t* size) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return false;
  *size = static_cast<std::uint64_t>(info.st_size);
  return true;
}

bool read_regular_file(const std::string& path, std::uint64_t max_bytes, std::vector<std::uint8_t>* out,
                       std::string* error) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    *error = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  if (!S_ISREG(info.st_mode)) {
    *error = "not a regular file";
    return false;
  }
  const std::uint64_t size = static_cast<std::uint64_t>(info.st_size);
  if (size > max_bytes) {
    *error = "is " + std::to_string(size) + " bytes, over the " + std::to_string(max_bytes) +
             "-byte cap";
    return false;
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) {
    *error = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  out->resize(static_cast<size_t>(size));
  const size_t got = size ? std::fread(out->data(), 1, out->size(), file) : 0;
  std::fclose(file);
  if (got != out->size()) {
    *error = "read " + std::to_string(got) + " of " + std::to_string(size) + " bytes";
    out->clear();
    return false;
  }
  return true;
}

ModelFolder::ModelFolder(const std::string& folder) {
  if (!folder.empty()) canonical_ = canonical_path(folder);
}

bool ModelFolder::contains(const std::string& joined_path, std::string* result, std::string* error) const {
  if (canonical_.empty()) {
    *error = "a model read from memory has no folder to read files from";
    return false;
  }
  const std::string path = canonical_path(joined_path);
  if (path.empty()) {
    *error = "file not found";
    return false;
  }
  // canonical_ may be "/" itself; otherwise require the separator so /models2 is not under /models.
  const std::string prefix = canonical_ == "/" ? canonical_ : canonical_ + "/";
  if (path.compare(0, prefix.size(), prefix) != 0) {
    *error = "leaves the model's folder";
    return false;
  }
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
    *error = "is not a regular file";
    return false;
  }
  *result = path;
  return true;
}

bool ModelFolder::resolve_uri(const std::string& uri, std::string* path, std::string* error) const {
  if (uri.empty()) {
    *error = "the URI is empty";
    return false;
  }
  // A scheme is letters, digits, + - . before the first ':' and before any '/'.
  const size_t colon = uri.find(':');
  const size_t slash = uri.find('/');
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash) && colon > 0) {
    *error = "the URI scheme '" + uri.substr(0, colon + 1) +
             "' is refused; only relative paths and data URIs are read";
    return false;
  }
  std::string decoded;
  if (!percent_decode(uri, &decoded)) {
    *error = "the URI has a malformed percent escape";
    return false;
  }
  if (decoded[0] == '/' || decoded[0] == '\\') {
    *error = "absolute paths are refused";
    return false;
  }
  return contains(canonical_ + "/" + decoded, path, error);
}

}  // namespace qv
