#include "gltf/decode_draco.h"

#include <cstring>
#include <memory>
#include <vector>

#include <draco/compression/decode.h>

#include "gltf/accessor_reader.h"
#include "gltf/draco_header.h"
#include "gltf/extension_value.h"
#include "gltf/message_number.h"
#include "gltf/primitive_mode.h"

namespace qv {
namespace {

// What a stream may declare per byte of itself. A regular grid of 8 million triangles compressed as hard
// as libdraco 1.5 can (speed 0, 11-bit positions) is 69 triangles per byte, a 2-bit one 500; real meshes
// at the default speed are 1 to 4. A stream declaring more is a bomb, not a mesh.
constexpr std::uint64_t kDracoElementsPerByte = 256;
// libdraco's own tables while it decodes (corner table, attribute values, the mesh): about 59 bytes per
// triangle measured on that grid; counted against the byte cap before it runs.
constexpr std::uint64_t kDracoBytesPerFace = 64;

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

template <typename T>
bool convert_values(const draco::PointAttribute& attribute, std::uint32_t points, int components, unsigned char* out) {
  T element[4];
  for (std::uint32_t i = 0; i < points; ++i) {
    const draco::AttributeValueIndex value = attribute.mapped_index(draco::PointIndex(i));
    if (!attribute.ConvertValue<T>(value, std::int8_t(components), element)) return false;
    std::memcpy(out + std::size_t(i) * sizeof(T) * std::size_t(components), element,
                sizeof(T) * std::size_t(components));
  }
  return true;
}

// The attribute's values for every point, as `component_type`, tightly packed.
bool write_attribute(const draco::PointAttribute& attribute, std::uint32_t points, int component_type, int components,
                     unsigned char* out) {
  switch (component_type) {
    case kComponentFloat: return convert_values<float>(attribute, points, components, out);
    case kComponentByte: return convert_values<std::int8_t>(attribute, points, components, out);
    case kComponentUnsignedByte: return convert_values<std::uint8_t>(attribute, points, components, out);
    case kComponentShort: return convert_values<std::int16_t>(attribute, points, components, out);
    case kComponentUnsignedShort: return convert_values<std::uint16_t>(attribute, points, components, out);
    case kComponentUnsignedInt: return convert_values<std::uint32_t>(attribute, points, components, out);
    default: return false;
  }
}

class DracoDecoder {
 public:
  DracoDecoder(std::uint64_t budget, tinygltf::Model* model, std::string* error)
      : budget_(budget), model_(*model), error_(error) {}

  bool primitive(tinygltf::Primitive* primitive, const std::string& where, const tinygltf::Value& ext) {
    where_ = where + ": KHR_draco_mesh_compression";
    std::uint64_t view_index = 0;
    if (!ext.Has("bufferView") || !extension_count(ext, "bufferView", 0, &view_index) ||
        view_index >= model_.bufferViews.size()) {
      return refuse("bufferView is missing or does not exist");
    }
    if (!ext.Has("attributes") || !ext.Get("attributes").IsObject()) return refuse("attributes is missing");
    if (primitive->mode != -1 && primitive->mode != kModeTriangles) {
      return refuse("mode " + std::to_string(primitive->mode) + " is not TRIANGLES");
    }
    if (primitive->indices < 0 || size_t(primitive->indices) >= model_.accessors.size()) {
      return refuse("the primitive has no indices accessor");
    }
    const tinygltf::BufferView& view = model_.bufferViews[size_t(view_index)];
    if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
      return refuse("bufferView's buffer does not exist");
    const std::vector<unsigned char>& data = model_.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
      return refuse("bufferView " + str(view_index) + " ends past its buffer (" + str(data.size()) + " bytes)");
    }

    const unsigned char* stream = data.data() + view.byteOffset;
    if (!counts_fit(stream, view.byteLength, *primitive, ext.Get("attributes"))) return false;

    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(stream), view.byteLength);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) return refuse("the stream does not decode (draco: " + decoded.status().error_msg_string() + ")");
    const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
    if (!mesh) return refuse("the stream does not decode");
    const std::uint32_t points = mesh->num_points();
    const std::uint64_t corners = std::uint64_t(mesh->num_faces()) * 3;

    // Everything goes to one new buffer; views start on 4-byte boundaries.
    std::vector<unsigned char> out;
    struct Placed {
      std::string semantic;
      int accessor;
      size_t offset, length;
    };
    std::vector<Placed> placed;
    for (const std::string& semantic : ext.Get("attributes").Keys()) {
      std::uint64_t id = 0;
      if (!extension_count(ext.Get("attributes"), semantic.c_str(), 0, &id))
        return refuse("attributes." + semantic + " is not an id");
      const auto found = primitive->attributes.find(semantic);
      if (found == primitive->attributes.end() || found->second < 0 ||
          size_t(found->second) >= model_.accessors.size()) {
        return refuse("attributes." + semantic + " has no accessor in the primitive");
      }
      const tinygltf::Accessor& accessor = model_.accessors[size_t(found->second)];
      const draco::PointAttribute* attribute = mesh->GetAttributeByUniqueId(std::uint32_t(id));
      if (!attribute) return refuse("the stream has no attribute " + str(id) + " (" + semantic + ")");
      if (accessor.count != points) {
        return refuse("decoded " + str(points) + " vertices but " + semantic + "'s accessor " +
                      std::to_string(found->second) + " has " + str(accessor.count));
      }
      const int components = type_components(accessor.type);
      const int size = component_size(accessor.componentType);
      if (components == 0 || size == 0) return refuse(semantic + "'s accessor has a type draco cannot fill");
      const size_t length = size_t(points) * size_t(components) * size_t(size);
      const size_t offset = (out.size() + 3) / 4 * 4;
      if (!charge(offset + length - out.size())) return false;
      out.resize(offset + length);
      if (!write_attribute(*attribute, points, accessor.componentType, components, out.data() + offset)) {
        return refuse(semantic + ": draco cannot convert its values to the accessor's component type");
      }
      placed.push_back({semantic, found->second, offset, length});
    }

    const tinygltf::Accessor& indices = model_.accessors[size_t(primitive->indices)];
    if (indices.count != corners) {
      return refuse("decoded " + str(corners / 3) + " triangles (" + str(corners) +
                    " indices) but the indices accessor " + std::to_string(primitive->indices) + " has " +
                    str(indices.count));
    }
    const int index_size = component_size(indices.componentType);
    if (indices.componentType != kComponentUnsignedByte && indices.componentType != kComponentUnsignedShort &&
        indices.componentType != kComponentUnsignedInt) {
      return refuse("the indices accessor is not unsigned byte, short or int");
    }
    const std::uint64_t index_max = index_size == 1 ? 0xFFull : index_size == 2 ? 0xFFFFull : 0xFFFFFFFFull;
    const size_t index_offset = (out.size() + 3) / 4 * 4;
    const size_t index_length = size_t(corners) * size_t(index_size);
    if (!charge(index_offset + index_length - out.size())) return false;
    out.resize(index_offset + index_length);
    unsigned char* cursor = out.data() + index_offset;
    for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f) {
      const draco::Mesh::Face& face = mesh->face(f);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t value = face[k].value();
        if (value > index_max) return refuse("index " + str(value) + " does not fit the indices' component type");
        if (index_size == 1) *cursor = std::uint8_t(value);
        if (index_size == 2) {
          const std::uint16_t v16 = std::uint16_t(value);
          std::memcpy(cursor, &v16, 2);
        }
        if (index_size == 4) std::memcpy(cursor, &value, 4);
        cursor += index_size;
      }
    }
    placed.push_back({"", primitive->indices, index_offset, index_length});

    const int buffer_index = int(model_.buffers.size());
    model_.buffers.emplace_back();
    model_.buffers.back().data = std::move(out);
    for (const Placed& p : placed) {
      tinygltf::BufferView new_view;
      new_view.buffer = buffer_index;
      new_view.byteOffset = p.offset;
      new_view.byteLength = p.length;
      model_.bufferViews.push_back(new_view);
      tinygltf::Accessor accessor = model_.accessors[size_t(p.accessor)];
      accessor.bufferView = int(model_.bufferViews.size() - 1);
      accessor.byteOffset = 0;
      accessor.sparse = {};
      model_.accessors.push_back(accessor);
      const int new_index = int(model_.accessors.size() - 1);
      if (p.semantic.empty()) {
        primitive->indices = new_index;
      } else {
        primitive->attributes[p.semantic] = new_index;
      }
    }
    primitive->mode = kModeTriangles;
    return true;
  }

 private:
  // The counts the stream's header declares, against the accessors, the stream's size and the byte cap,
  // before libdraco allocates anything from them.
  bool counts_fit(const unsigned char* stream, std::size_t size, const tinygltf::Primitive& primitive,
                  const tinygltf::Value& attributes) {
    const Expected<DracoCounts> counts = read_draco_counts(stream, size);
    if (!counts) return refuse("the stream does not decode (" + counts.error().message + ")");
    const std::uint64_t corners = std::uint64_t(counts->faces) * 3;
    const tinygltf::Accessor& indices = model_.accessors[size_t(primitive.indices)];
    if (corners != indices.count) {
      return refuse("the stream declares " + str(counts->faces) + " triangles (" + str(corners) +
                    " indices) but the indices accessor " + std::to_string(primitive.indices) + " has " +
                    str(indices.count));
    }
    for (const std::string& semantic : attributes.Keys()) {
      const auto found = primitive.attributes.find(semantic);
      if (found == primitive.attributes.end() || found->second < 0 || size_t(found->second) >= model_.accessors.size())
        continue;  // refused by name below
      const std::uint64_t count = model_.accessors[size_t(found->second)].count;
      // Sequential streams decode to exactly their points; edgebreaker's seams may add points to its vertices.
      if (counts->edgebreaker ? count < counts->vertices : count != counts->vertices) {
        return refuse("the stream declares " + str(counts->vertices) + " vertices but " + semantic + "'s accessor " +
                      std::to_string(found->second) + " has " + str(count));
      }
    }
    const std::uint64_t most = kDracoElementsPerByte * size;
    if (counts->faces > most || counts->vertices > most) {
      return refuse("the stream declares " + str(counts->faces) + " triangles and " + str(counts->vertices) +
                    " vertices in " + str(size) + " bytes, more than " + str(kDracoElementsPerByte) + " per byte");
    }
    if (std::uint64_t(counts->faces) * kDracoBytesPerFace > budget_) {
      return refuse("decoding " + str(counts->faces) + " triangles needs more than the byte cap leaves");
    }
    return true;
  }

  bool refuse(const std::string& why) {
    *error_ = where_ + ": " + why;
    return false;
  }

  bool charge(std::uint64_t bytes) {
    if (bytes > budget_) return refuse("the decoded data exceeds the byte cap");
    budget_ -= bytes;
    return true;
  }

  std::uint64_t budget_;
  tinygltf::Model& model_;
  std::string* error_;
  std::string where_;
};

}  // namespace

Expected<void> decode_draco_primitives(std::uint64_t budget_bytes, tinygltf::Model* model) {
  std::string error;
  DracoDecoder decoder(budget_bytes, model, &error);
  for (size_t m = 0; m < model->meshes.size(); ++m) {
    for (size_t p = 0; p < model->meshes[m].primitives.size(); ++p) {
      tinygltf::Primitive& primitive = model->meshes[m].primitives[p];
      const tinygltf::Value* ext = find_extension(primitive.extensions, "KHR_draco_mesh_compression");
      if (!ext) continue;
      if (!decoder.primitive(&primitive, "meshes[" + str(m) + "].primitives[" + str(p) + "]", *ext)) {
        return fail(ErrorKind::bad_input, error);
      }
    }
  }
  return {};
}

}  // namespace qv
