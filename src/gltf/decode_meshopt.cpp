#include "gltf/decode_meshopt.h"

#include <cstring>
#include <map>

#include <meshoptimizer.h>

#include "gltf/extension_value.h"
#include "gltf/message_number.h"

namespace qv {
namespace {

// "meshes[0].primitives[1].attributes.NORMAL" for the first primitive reading each bufferView.
std::map<int, std::string> first_readers(const tinygltf::Model& model) {
  std::map<int, std::string> readers;
  auto note = [&](int accessor, const std::string& where) {
    if (accessor < 0 || size_t(accessor) >= model.accessors.size()) return;
    readers.emplace(model.accessors[size_t(accessor)].bufferView, where);
  };
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = model.meshes[m].primitives[p];
      const std::string where = "meshes[" + str(m) + "].primitives[" + str(p) + "]";
      for (const auto& [semantic, accessor] : primitive.attributes) note(accessor, where + ".attributes." + semantic);
      note(primitive.indices, where + ".indices");
    }
  }
  return readers;
}

struct Stream {
  std::uint64_t buffer = 0, offset = 0, length = 0, stride = 0, count = 0;
  std::string mode, filter;
};

bool read_stream(const tinygltf::Value& ext, Stream* s) {
  s->mode = extension_string(ext, "mode", "");
  s->filter = extension_string(ext, "filter", "NONE");
  return ext.Has("buffer") && ext.Has("byteLength") && ext.Has("byteStride") && ext.Has("count") &&
         extension_count(ext, "buffer", 0, &s->buffer) && extension_count(ext, "byteOffset", 0, &s->offset) &&
         extension_count(ext, "byteLength", 0, &s->length) && extension_count(ext, "byteStride", 0, &s->stride) &&
         extension_count(ext, "count", 0, &s->count);
}

// The spec's constraints on mode, stride, count and filter; an empty string when they hold.
std::string stream_problem(const Stream& s) {
  if (s.mode == "ATTRIBUTES") {
    if (s.stride == 0 || s.stride % 4 != 0 || s.stride > 256) {
      return "byteStride " + str(s.stride) + " is not a multiple of 4 in [4, 256] (mode ATTRIBUTES)";
    }
    if (s.filter == "NONE") return "";
    if (s.filter == "OCTAHEDRAL")
      return s.stride == 4 || s.stride == 8 ? "" : "filter OCTAHEDRAL needs byteStride 4 or 8";
    if (s.filter == "QUATERNION") return s.stride == 8 ? "" : "filter QUATERNION needs byteStride 8";
    if (s.filter == "EXPONENTIAL") return "";
    return "filter \"" + s.filter + "\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL";
  }
  if (s.mode == "TRIANGLES" || s.mode == "INDICES") {
    if (s.stride != 2 && s.stride != 4) return "byteStride " + str(s.stride) + " is not 2 or 4 (mode " + s.mode + ")";
    if (s.mode == "TRIANGLES" && s.count % 3 != 0)
      return "count " + str(s.count) + " is not a multiple of 3 (mode TRIANGLES)";
    if (s.filter != "NONE") return "filter " + s.filter + " is only for mode ATTRIBUTES";
    return "";
  }
  return "mode \"" + s.mode + "\" is not ATTRIBUTES, TRIANGLES or INDICES";
}

}  // namespace

Expected<void> decode_meshopt_views(const std::vector<FallbackBuffer>& fallbacks, tinygltf::Model* model) {
  // The stubbed buffers get their declared size back (charged to the byte cap by the precheck).
  for (const FallbackBuffer& fallback : fallbacks) {
    if (fallback.index >= model->buffers.size()) continue;
    std::vector<unsigned char>& data = model->buffers[fallback.index].data;
    data.assign(size_t(fallback.byte_length), 0);
  }
  std::map<int, std::string> readers;
  bool readers_known = false;
  std::vector<unsigned char> decoded;
  for (size_t v = 0; v < model->bufferViews.size(); ++v) {
    tinygltf::BufferView& view = model->bufferViews[v];
    const tinygltf::Value* ext = find_extension(view.extensions, "EXT_meshopt_compression");
    if (!ext) continue;
    if (!readers_known) {
      readers = first_readers(*model);
      readers_known = true;
    }
    const auto reader = readers.find(int(v));
    const std::string where = (reader != readers.end() ? reader->second + ": " : std::string()) + "bufferViews[" +
                              str(v) + "].extensions.EXT_meshopt_compression";
    auto refuse = [&](const std::string& why) { return fail(ErrorKind::bad_input, where + ": " + why); };
    Stream s;
    if (!read_stream(*ext, &s)) return refuse("needs whole numbers buffer, byteLength, byteStride and count");
    if (const std::string why = stream_problem(s); !why.empty()) return refuse(why);
    if (s.buffer >= model->buffers.size()) return refuse("buffer " + str(s.buffer) + " does not exist");
    const std::vector<unsigned char>& source = model->buffers[size_t(s.buffer)].data;
    if (s.offset > source.size() || s.length > source.size() - s.offset) {
      return refuse("the compressed " + str(s.length) + " bytes at offset " + str(s.offset) + " end past buffer " +
                    str(s.buffer) + " (" + str(source.size()) + " bytes)");
    }
    const std::uint64_t size = s.count * s.stride;  // both below 2^31: no overflow
    if (size > view.byteLength) {
      return refuse("count " + str(s.count) + " x byteStride " + str(s.stride) + " = " + str(size) +
                    " bytes, more than the bufferView's byteLength " + str(view.byteLength));
    }
    if (view.buffer < 0 || size_t(view.buffer) >= model->buffers.size()) {
      return refuse("the bufferView's buffer " + std::to_string(view.buffer) + " does not exist");
    }
    std::vector<unsigned char>& target = model->buffers[size_t(view.buffer)].data;
    if (view.byteOffset > target.size() || size > target.size() - view.byteOffset) {
      return refuse("the decoded " + str(size) + " bytes at offset " + str(view.byteOffset) + " end past buffer " +
                    std::to_string(view.buffer) + " (" + str(target.size()) + " bytes)");
    }
    // Decoded beside, then copied: the compressed bytes may share the target buffer.
    decoded.assign(size_t(size), 0);
    const unsigned char* bytes = source.data() + s.offset;
    int status = 0;
    if (s.mode == "ATTRIBUTES") {
      status = meshopt_decodeVertexBuffer(decoded.data(), size_t(s.count), size_t(s.stride), bytes, size_t(s.length));
      if (status == 0 && s.filter == "OCTAHEDRAL")
        meshopt_decodeFilterOct(decoded.data(), size_t(s.count), size_t(s.stride));
      if (status == 0 && s.filter == "QUATERNION")
        meshopt_decodeFilterQuat(decoded.data(), size_t(s.count), size_t(s.stride));
      if (status == 0 && s.filter == "EXPONENTIAL")
        meshopt_decodeFilterExp(decoded.data(), size_t(s.count), size_t(s.stride));
    } else if (s.mode == "TRIANGLES") {
      status = meshopt_decodeIndexBuffer(decoded.data(), size_t(s.count), size_t(s.stride), bytes, size_t(s.length));
    } else {
      status = meshopt_decodeIndexSequence(decoded.data(), size_t(s.count), size_t(s.stride), bytes, size_t(s.length));
    }
    if (status != 0)
      return refuse("the " + s.mode + " stream does not decode (meshoptimizer error " + std::to_string(status) + ")");
    std::memcpy(target.data() + view.byteOffset, decoded.data(), decoded.size());
    // Only decoded bytes are data: an accessor reaching past them is refused by validate_model.h
    // ("ends N bytes past bufferView"), naming the primitive whose count disagrees.
    view.byteLength = size;
  }
  return {};
}

}  // namespace qv
