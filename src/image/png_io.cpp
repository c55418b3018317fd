// png_io.cpp: PNG encode/decode through stb. Debian's libstb.so already contains the stb_image and
// stb_image_write implementations (nm shows stbi_load_from_memory and stbi_write_png_to_func as T), so
// this file includes the headers only; defining STB_*_IMPLEMENTATION here would duplicate the symbols.
#include "image/png_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

namespace qv {

namespace {

constexpr unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
// The IEND chunk is always the same 12 bytes: length 0, type "IEND", CRC of "IEND".
constexpr unsigned char png_iend_chunk[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
// A file over this size is not a screenshot; refuse before reading it into memory.
constexpr std::uintmax_t max_png_file_bytes = 512u * 1024u * 1024u;

void set_error(std::string* error, std::string message) {
  if (error) *error = std::move(message);
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

std::string stb_reason() {
  const char* reason = stbi_failure_reason();
  return reason ? reason : "unknown decoder error";
}

struct FileSink {
  std::FILE* file = nullptr;
  bool ok = true;
};

void write_to_file(void* context, void* data, int size) {
  auto* sink = static_cast<FileSink*>(context);
  if (size > 0 && std::fwrite(data, 1, static_cast<std::size_t>(size), sink->file) != static_cast<std::size_t>(size))
    sink->ok = false;
}

// stb's defaults (level 8, and all five row filters tried on every row to pick one) cost ~100 ms for a
// 1024x1024 screenshot here. Filter 0 ("none") with level 5 (stb raises anything lower to 5) halves
// that, and screenshots, mostly flat background, come out within ~5 % of the default's size (measured
// on the bundled model and a 1M-triangle sphere at 1024x1024). The settings are stb globals: set once.
void use_fast_png_settings() {
  static const bool once = [] {
    stbi_write_force_png_filter = 0;
    stbi_write_png_compression_level = 5;
    return true;
  }();
  (void)once;
}

}  // namespace

bool write_png(const std::string& path, const Image& image, std::string* error) {
  if (!is_valid(image)) {
    set_error(error, "cannot write PNG " + quoted(path) + ": invalid image (" + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " with " + std::to_string(image.rgba.size()) +
                         " bytes, expected width*height*4)");
    return false;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    set_error(error, "cannot write PNG " + quoted(path) + ": folder " + quoted(parent.string()) + " does not exist");
    return false;
  }
  FileSink sink;
  sink.file = std::fopen(path.c_str(), "wb");
  if (!sink.file) {
    set_error(error, "cannot write PNG " + quoted(path) + ": " + std::strerror(errno));
    return false;
  }
  use_fast_png_settings();
  const int encoded = stbi_write_png_to_func(write_to_file, &sink, image.width, image.height, 4, image.rgba.data(),
                                             image.width * 4);
  const bool closed = std::fclose(sink.file) == 0;
  if (!encoded || !sink.ok || !closed) {
    fs::remove(path, ec);  // a half-written PNG would later read as "truncated"; leave nothing instead
    set_error(error, "cannot write PNG " + quoted(path) + (encoded ? ": write failed (disk full?)" : ": encoding failed"));
    return false;
  }
  return true;
}

std::optional<Image> read_png(const std::string& path, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) {
    set_error(error, "cannot read PNG " + quoted(path) + ": file does not exist");
    return std::nullopt;
  }
  if (!fs::is_regular_file(status)) {
    set_error(error, "cannot read PNG " + quoted(path) + ": not a regular file");
    return std::nullopt;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > max_png_file_bytes) {
    set_error(error, "cannot read PNG " + quoted(path) + (ec ? ": " + ec.message() : ": file larger than 512 MiB"));
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    set_error(error, "cannot read PNG " + quoted(path) + ": read failed");
    return std::nullopt;
  }
  if (bytes.size() < sizeof(png_signature) || std::memcmp(bytes.data(), png_signature, sizeof(png_signature)) != 0) {
    set_error(error, quoted(path) + " is not a PNG file (no PNG signature)");
    return std::nullopt;
  }
  // stb (2.27 here) still decodes a file cut inside its final IEND chunk; requiring the complete IEND
  // makes every truncation an error, so a half-copied golden is reported as such.
  if (bytes.size() < sizeof(png_signature) + sizeof(png_iend_chunk) ||
      std::memcmp(bytes.data() + bytes.size() - sizeof(png_iend_chunk), png_iend_chunk, sizeof(png_iend_chunk)) != 0) {
    set_error(error, "PNG " + quoted(path) + " is truncated (no IEND chunk at the end)");
    return std::nullopt;
  }
  const int length = static_cast<int>(bytes.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
    set_error(error, "PNG " + quoted(path) + " is corrupt: " + stb_reason());
    return std::nullopt;
  }
  if (width <= 0 || height <= 0 || width > max_png_side_px || height > max_png_side_px) {
    set_error(error, "PNG " + quoted(path) + " has an unsupported size " + std::to_string(width) + "x" +
                         std::to_string(height) + " (at most " + std::to_string(max_png_side_px) + " per side)");
    return std::nullopt;
  }
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4);
  if (!pixels) {
    set_error(error, "PNG " + quoted(path) + " is corrupt: " + stb_reason());
    return std::nullopt;
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return image;
}

}  // namespace qv
