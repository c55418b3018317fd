#include "gltf/draco_header.h"

#include <cstring>

namespace qv {
namespace {

// A cursor over the stream that reads as libdraco's DecoderBuffer does: little-endian fixed-size
// values, and varints of at most 5 bytes, low 7 bits first, wrapping in 32 bits as libdraco's do.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool u8(std::uint8_t* out) { return bytes(out, 1); }
  bool u16(std::uint16_t* out) {
    std::uint8_t b[2];
    if (!bytes(b, 2)) return false;
    *out = std::uint16_t(b[0] | b[1] << 8);
    return true;
  }
  bool u32(std::uint32_t* out) {
    std::uint8_t b[4];
    if (!bytes(b, 4)) return false;
    *out = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
    return true;
  }
  bool varint(std::uint32_t* out) {
    std::uint8_t b[5];
    int n = 0;
    do {
      if (n == 5 || !u8(&b[n])) return false;
    } while (b[n++] & 0x80);
    std::uint32_t value = b[n - 1];
    for (int i = n - 2; i >= 0; --i) value = (value << 7) | (b[i] & 0x7F);
    *out = value;
    return true;
  }
  bool skip(std::uint64_t count) {
    if (count > size_ - at_) return false;
    at_ += std::size_t(count);
    return true;
  }
  std::size_t remaining() const { return size_ - at_; }

 private:
  bool bytes(void* out, std::size_t count) {
    if (count > size_ - at_) return false;
    std::memcpy(out, data_ + at_, count);
    at_ += count;
    return true;
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// Metadata (metadata_decoder.cc): per attribute a varint id and a metadata, then the geometry's. A
// metadata is its entries (a u8-sized name, a varint-sized value of at least one byte) and its
// sub-metadata, each a u8-sized name and a metadata. Sub-metadata have the same shape wherever they sit,
// so a count of those still to read replaces libdraco's stack.
bool skip_metadata(Reader& in) {
  std::uint64_t pending = 0;
  for (bool root = true; root || pending > 0; root = false) {
    std::uint8_t name_length = 0;
    if (!root && (--pending, !in.u8(&name_length) || !in.skip(name_length))) return false;
    std::uint32_t entries = 0, sub = 0;
    if (!in.varint(&entries)) return false;
    for (std::uint32_t i = 0; i < entries; ++i) {
      std::uint32_t value_length = 0;
      if (!in.u8(&name_length) || !in.skip(name_length) || !in.varint(&value_length) || value_length == 0 ||
          !in.skip(value_length))
        return false;
    }
    if (!in.varint(&sub) || sub > in.remaining()) return false;
    pending += sub;
  }
  return true;
}

bool skip_geometry_metadata(Reader& in) {
  std::uint32_t attributes = 0;
  if (!in.varint(&attributes)) return false;
  for (std::uint32_t i = 0; i < attributes; ++i) {
    std::uint32_t id = 0;
    if (!in.varint(&id) || !skip_metadata(in)) return false;
  }
  return skip_metadata(in);
}

}  // namespace

Expected<DracoCounts> read_draco_counts(const std::uint8_t* data, std::size_t size) {
  const auto early = [] { return fail(ErrorKind::bad_input, "the Draco header ends early"); };
  Reader in(data, size);
  char magic[5];
  std::uint8_t major = 0, minor = 0, type = 0, method = 0;
  std::uint16_t flags = 0;
  for (char& c : magic)
    if (!in.u8(reinterpret_cast<std::uint8_t*>(&c))) return fail(ErrorKind::bad_input, "not a Draco stream");
  if (std::memcmp(magic, "DRACO", 5) != 0) return fail(ErrorKind::bad_input, "not a Draco stream");
  if (!in.u8(&major) || !in.u8(&minor) || !in.u8(&type) || !in.u8(&method) || !in.u16(&flags)) return early();
  if (type != 1) return fail(ErrorKind::bad_input, "a Draco point cloud or unknown geometry, not a triangle mesh");
  if (method > 1) return fail(ErrorKind::bad_input, "an unknown Draco method " + std::to_string(method));
  const int version = major * 256 + minor;
  if (version >= 0x0103 && (flags & 0x8000) && !skip_geometry_metadata(in)) {
    return fail(ErrorKind::bad_input, "the Draco metadata does not parse");
  }
  DracoCounts counts;
  counts.edgebreaker = method == 1;
  const auto count = [&](bool fixed, std::uint32_t* out) { return fixed ? in.u32(out) : in.varint(out); };
  if (!counts.edgebreaker) {
    if (!count(version < 0x0202, &counts.faces) || !count(version < 0x0202, &counts.vertices)) return early();
    return counts;
  }
  std::uint8_t traversal = 0;
  if (!in.u8(&traversal)) return early();
  std::uint32_t new_vertices = 0;
  if (version < 0x0202 && !count(version < 0x0200, &new_vertices)) return early();
  if (!count(version < 0x0200, &counts.vertices) || !count(version < 0x0200, &counts.faces)) return early();
  return counts;
}

}  // namespace qv
