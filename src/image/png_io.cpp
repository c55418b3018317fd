// png_io.cpp: PNG decode through stb; encode through zlib when the build found it (QUATVIEW_HAVE_ZLIB),
// through stb otherwise. Debian's libstb.so already contains the stb_image and stb_image_write
// implementations (nm shows stbi_load_from_memory and stbi_write_png_to_func as T), so this file includes
// the headers only; defining STB_*_IMPLEMENTATION here would duplicate the symbols.
//
// Why zlib for writing: a 1024x1024 screenshot took stb ~100 ms at its defaults (level 8, five row
// filters tried on every row), ~45 ms at filter 0 and level 5; zlib at level 2 with filter 0 takes
// ~10 ms and gives smaller files (bundled model 32 KB against stb's 50 KB, a 1M-triangle sphere 230 KB
// against 251 KB; measured here on Mesa's 1024x1024 pictures).
#include "image/png_io.h"

#include "fileio/atomic_file.h"
#include "fileio/regular_file.h"
#include "image/render_size.h"
#include "text/printable.h"

#include <stb_image.h>
#include <stb_image_write.h>
#if QUATVIEW_HAVE_ZLIB
#include <zlib.h>
#endif

#include <unistd.h>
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

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
// The IEND chunk is always the same 12 bytes: length 0, type "IEND", CRC of "IEND".
constexpr unsigned char kPngIendChunk[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
// A file over this size is not a screenshot; refuse before reading it into memory.
constexpr std::uintmax_t kMaxPngFileBytes = 512u * 1024u * 1024u;

std::string quoted(const std::string& path) { return quoted_printable(path); }

std::string stb_reason() {
  const char* reason = stbi_failure_reason();
  return reason ? reason : "unknown decoder error";
}

#if QUATVIEW_HAVE_ZLIB
void put_u32_be(std::string& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                     static_cast<char>(v)};
  out.append(b, 4);
}

// Appends the chunk's length, type, data and CRC (of type and data, as the PNG specification says).
void put_chunk(std::string& out, const char type[4], const unsigned char* data, std::size_t size) {
  put_u32_be(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.append(type, 4);
  if (size) out.append(reinterpret_cast<const char*>(data), size);
  put_u32_be(out, static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start),
                                                   static_cast<uInt>(out.size() - start))));
}

// The whole PNG file: 8-bit RGBA, no interlace, every row with filter 0 (none), one IDAT chunk. Rows are
// fed to deflate straight from the image, so nothing is copied. False when zlib fails (out of memory).
bool encode_png_zlib(const Image& image, std::string* png) {
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
  z_stream z{};
  if (deflateInit(&z, 2) != Z_OK) return false;  // level 2: see the file comment
  std::vector<unsigned char> idat(deflateBound(&z, static_cast<uLong>((row_bytes + 1) * image.height)));
  z.next_out = idat.data();
  z.avail_out = static_cast<uInt>(idat.size());
  unsigned char filter_none = 0;
  bool ok = true;
  for (int y = 0; y < image.height && ok; ++y) {
    z.next_in = &filter_none;
    z.avail_in = 1;
    ok = deflate(&z, Z_NO_FLUSH) == Z_OK;
    // deflate reads but never writes its input; zlib's API lacks the const.
    z.next_in = const_cast<unsigned char*>(image.rgba.data() + row_bytes * static_cast<std::size_t>(y));
    z.avail_in = static_cast<uInt>(row_bytes);
    ok = ok && deflate(&z, Z_NO_FLUSH) == Z_OK;
  }
  ok = ok && deflate(&z, Z_FINISH) == Z_STREAM_END;
  const std::size_t idat_size = z.total_out;
  deflateEnd(&z);
  if (!ok) return false;

  unsigned char header[13] = {};
  const std::uint32_t w = static_cast<std::uint32_t>(image.width), h = static_cast<std::uint32_t>(image.height);
  for (int i = 0; i < 4; ++i) {
    header[i] = static_cast<unsigned char>(w >> (24 - 8 * i));
    header[4 + i] = static_cast<unsigned char>(h >> (24 - 8 * i));
  }
  header[8] = 8;  // bits per channel
  header[9] = 6;  // colour type: RGBA
  png->clear();
  png->reserve(sizeof(kPngSignature) + 25 + idat_size + 12 + sizeof(kPngIendChunk));
  png->append(reinterpret_cast<const char*>(kPngSignature), sizeof(kPngSignature));
  put_chunk(*png, "IHDR", header, sizeof(header));
  put_chunk(*png, "IDAT", idat.data(), idat_size);
  png->append(reinterpret_cast<const char*>(kPngIendChunk), sizeof(kPngIendChunk));
  return true;
}
#else
void append_bytes(void* context, void* data, int size) {
  if (size > 0) static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}
#endif

}  // namespace

Expected<std::string> png_bytes(const Image& image) {
  if (!is_valid(image)) {
    return fail(ErrorKind::cannot_write, "invalid image (" + std::to_string(image.width) + "x" +
                                             std::to_string(image.height) + " with " +
                                             std::to_string(image.rgba.size()) + " bytes, expected width*height*4)");
  }
  std::string png;
#if QUATVIEW_HAVE_ZLIB
  if (!encode_png_zlib(image, &png)) return fail(ErrorKind::cannot_write, "encoding failed (out of memory?)");
#else
  // stb's defaults (level 8, five row filters tried per row) cost ~100 ms at 1024x1024; filter 0 with
  // level 5 (stb raises anything lower to 5) halves that, files within ~5 %. They are stb globals.
  static const bool once = [] {
    stbi_write_force_png_filter = 0;
    stbi_write_png_compression_level = 5;
    return true;
  }();
  (void)once;
  if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4))
    return fail(ErrorKind::cannot_write, "encoding failed (out of memory?)");
#endif
  return png;
}

Expected<void> write_png(const std::string& path, const Image& image) {
  const Expected<std::string> png = png_bytes(image);
  if (!png) return fail(ErrorKind::cannot_write, "cannot write PNG " + quoted(path) + ": " + png.error().message);
  // Atomic: a failed or interrupted write leaves the old file as it was (see fileio/atomic_file.h).
  return write_file_atomically(path, *png, "PNG");
}

Expected<Image> read_png(const std::string& path) {
  // Every check on the opened descriptor: a name swapped for a FIFO or a device after a check is caught.
  struct stat info {};
  const Expected<int> opened = open_regular_file(path, &info);
  if (!opened) {
    const std::string& why = opened.error().message;
    return fail(ErrorKind::bad_input,
                "cannot read PNG " + quoted(path) + ": " +
                    (why.find(std::strerror(ENOENT)) != std::string::npos ? "file does not exist" : why));
  }
  const int fd = *opened;
  const std::uint64_t size = static_cast<std::uint64_t>(info.st_size);
  if (size > kMaxPngFileBytes) {
    ::close(fd);
    return fail(ErrorKind::bad_input, "cannot read PNG " + quoted(path) + ": file larger than 512 MiB");
  }
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  const long long got = read_fully(fd, bytes.data(), bytes.size());
  ::close(fd);
  if (got < 0) {
    return fail(ErrorKind::bad_input, "cannot read PNG " + quoted(path) + ": read failed");
  }
  bytes.resize(static_cast<std::size_t>(got));
  if (bytes.size() < sizeof(kPngSignature) || std::memcmp(bytes.data(), kPngSignature, sizeof(kPngSignature)) != 0) {
    return fail(ErrorKind::bad_input, quoted(path) + " is not a PNG file (no PNG signature)");
  }
  // stb (2.27 here) still decodes a file cut inside its final IEND chunk; requiring the complete IEND
  // makes every truncation an error, so a half-copied golden is reported as such.
  if (bytes.size() < sizeof(kPngSignature) + sizeof(kPngIendChunk) ||
      std::memcmp(bytes.data() + bytes.size() - sizeof(kPngIendChunk), kPngIendChunk, sizeof(kPngIendChunk)) != 0) {
    return fail(ErrorKind::bad_input, "PNG " + quoted(path) + " is truncated (no IEND chunk at the end)");
  }
  const int length = static_cast<int>(bytes.size());
  int width = 0, height = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
    return fail(ErrorKind::bad_input, "PNG " + quoted(path) + " is corrupt: " + stb_reason());
  }
  if (width <= 0 || height <= 0 || width > kMaxRenderSide || height > kMaxRenderSide) {
    return fail(ErrorKind::bad_input, "PNG " + quoted(path) + " has an unsupported size " + std::to_string(width) +
                                          "x" + std::to_string(height) + " (at most " + std::to_string(kMaxRenderSide) +
                                          " per side)");
  }
  stbi_uc* pixels = stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4);
  if (!pixels) {
    return fail(ErrorKind::bad_input, "PNG " + quoted(path) + " is corrupt: " + stb_reason());
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  stbi_image_free(pixels);
  return image;
}

}  // namespace qv
