#include "gltf/document_integers.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>

namespace qv {
namespace {

constexpr double kMaxExact = 9007199254740991.0;  // 2^53 - 1
constexpr double kMaxInt = 2147483647.0;          // where tinygltf stores an int

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string count_text(double v) { return std::to_string(static_cast<std::uint64_t>(v)); }

class Checker {
 public:
  explicit Checker(const JsonValue& root) : root_(root) { empty_.kind = JsonValue::Kind::array; }

  const std::string& error() const { return error_; }  // the first failure's sentence

  bool run() {
    static const char* const kArrays[] = {"accessors", "animations", "buffers", "bufferViews", "cameras",
                                          "images",    "materials",  "meshes",  "nodes",       "samplers",
                                          "scenes",    "skins",      "textures"};
    for (const char* name : kArrays) {
      if (!array_field(root_, name, name)) return false;
    }
    return reference(root_, "scene", "scene", "scenes") && scenes() && nodes() && meshes() && accessors() &&
           buffer_views() && images() && textures() && samplers() && materials() && skins() && animations();
  }

 private:
  bool fail(const std::string& message) {
    error_ = message;
    return false;
  }

  // The array at root[name] (empty when absent), or false when it is something else.
  const JsonValue* array_field(const JsonValue& object, const char* key, const std::string& path) {
    const JsonValue* value = object.find(key);
    if (!value) return &empty_;
    if (!value->is_array()) {
      fail(path + " is " + kind_name(value->kind) + ", not an array");
      return nullptr;
    }
    return value;
  }

  std::size_t size_of(const char* array) const {
    const JsonValue* value = root_.find(array);
    return value && value->is_array() ? value->array.size() : 0;
  }

  // Calls each(element, path) for the objects of root[array].
  bool each_object(const char* array, const std::function<bool(const JsonValue&, const std::string&)>& each) {
    const JsonValue* list = root_.find(array);
    if (!list) return true;
    for (std::size_t i = 0; i < list->array.size(); ++i) {
      const std::string path = std::string(array) + "[" + std::to_string(i) + "]";
      if (!list->array[i].is_object()) return fail(path + " is " + kind_name(list->array[i].kind) + ", not an object");
      if (!each(list->array[i], path)) return false;
    }
    return true;
  }

  // The object at object[key], nullptr when absent, &empty_ after a failure (check error_).
  const JsonValue* object_field(const JsonValue& object, const char* key, const std::string& path, bool* ok) {
    const JsonValue* value = object.find(key);
    *ok = true;
    if (!value) return nullptr;
    if (!value->is_object()) {
      *ok = fail(path + " is " + kind_name(value->kind) + ", not an object");
      return nullptr;
    }
    return value;
  }

  bool whole(const JsonValue& value, const std::string& path, double min, double max) {
    if (!value.is_number()) return fail(path + " is " + kind_name(value.kind) + ", not a number");
    const double v = value.number;
    if (!(v >= min && v <= max) || std::floor(v) != v) {
      return fail(path + " is " + number_text(v) + "; it must be a whole number from " + count_text(min) + " to " +
                  count_text(max));
    }
    return true;
  }

  // An optional integer field.
  bool integer(const JsonValue& object, const char* key, const std::string& path, double min = 0,
               double max = kMaxExact) {
    const JsonValue* value = object.find(key);
    return !value || whole(*value, path + "." + key, min, max);
  }

  // An index into root[array] given as `value` at `path`.
  bool index_into(const JsonValue& value, const std::string& path, const char* array) {
    if (!whole(value, path, 0, kMaxInt)) return false;
    const std::size_t size = size_of(array);
    if (value.number >= static_cast<double>(size)) {
      return fail(path + ": " + singular(array) + " " + count_text(value.number) + " does not exist (" +
                  std::to_string(size) + " " + array + ")");
    }
    return true;
  }

  // "meshes" -> "mesh", "accessors" -> "accessor".
  static std::string singular(const std::string& array) {
    if (array == "meshes") return "mesh";
    return array.substr(0, array.size() - 1);
  }

  // A texture or image reference: a bad one costs only the texture (a warning downstream, see
  // extract_mesh.h), so here it need only be a whole number tinygltf can hold.
  bool soft_reference(const JsonValue& object, const char* key, const std::string& path) {
    const JsonValue* value = object.find(key);
    return !value || whole(*value, path, 0, kMaxInt);
  }

  bool reference(const JsonValue& object, const char* key, const std::string& path, const char* array) {
    const JsonValue* value = object.find(key);
    return !value || index_into(*value, path, array);
  }

  bool reference_list(const JsonValue& object, const char* key, const std::string& path, const char* array) {
    const JsonValue* list = array_field(object, key, path);
    if (!list) return false;
    for (std::size_t i = 0; i < list->array.size(); ++i) {
      if (!index_into(list->array[i], path + "[" + std::to_string(i) + "]", array)) return false;
    }
    return true;
  }

  // --- The document, object kind by object kind ---

  bool scenes() {
    return each_object("scenes", [&](const JsonValue& scene, const std::string& path) {
      return reference_list(scene, "nodes", path + ".nodes", "nodes");
    });
  }

  bool nodes() {
    return each_object("nodes", [&](const JsonValue& node, const std::string& path) {
      return reference(node, "camera", path + ".camera", "cameras") &&
             reference(node, "skin", path + ".skin", "skins") && reference(node, "mesh", path + ".mesh", "meshes") &&
             reference_list(node, "children", path + ".children", "nodes");
    });
  }

  bool attribute_map(const JsonValue& object, const std::string& path) {
    if (!object.is_object()) return fail(path + " is " + kind_name(object.kind) + ", not an object");
    for (const auto& [semantic, accessor] : object.object) {
      if (!index_into(accessor, path + "." + semantic, "accessors")) return false;
    }
    return true;
  }

  bool meshes() {
    return each_object("meshes", [&](const JsonValue& mesh, const std::string& path) {
      const JsonValue* primitives = mesh.find("primitives");
      if (!primitives) return fail(path + ".primitives is missing (a mesh has at least one primitive)");
      if (!primitives->is_array())
        return fail(path + ".primitives is " + kind_name(primitives->kind) + ", not an array");
      if (primitives->array.empty()) {
        return fail(path + ".primitives is empty; glTF requires at least one primitive per mesh (minItems: 1)");
      }
      for (std::size_t p = 0; p < primitives->array.size(); ++p) {
        const JsonValue& primitive = primitives->array[p];
        const std::string where = path + ".primitives[" + std::to_string(p) + "]";
        if (!primitive.is_object()) return fail(where + " is " + kind_name(primitive.kind) + ", not an object");
        const JsonValue* attributes = primitive.find("attributes");
        if (!attributes) return fail(where + ".attributes is missing");
        if (!attribute_map(*attributes, where + ".attributes")) return false;
        if (!reference(primitive, "indices", where + ".indices", "accessors") ||
            !reference(primitive, "material", where + ".material", "materials") ||
            !integer(primitive, "mode", where, 0, 6)) {
          return false;
        }
        if (!draco_extension(primitive, where)) return false;
        const JsonValue* targets = array_field(primitive, "targets", where + ".targets");
        if (!targets) return false;
        for (std::size_t t = 0; t < targets->array.size(); ++t) {
          if (!attribute_map(targets->array[t], where + ".targets[" + std::to_string(t) + "]")) return false;
        }
      }
      return true;
    });
  }

  bool accessors() {
    return each_object("accessors", [&](const JsonValue& accessor, const std::string& path) {
      if (!reference(accessor, "bufferView", path + ".bufferView", "bufferViews") ||
          !integer(accessor, "byteOffset", path) || !integer(accessor, "componentType", path, 0, kMaxInt) ||
          !integer(accessor, "count", path, 1)) {
        return false;
      }
      bool ok = true;
      const JsonValue* sparse = object_field(accessor, "sparse", path + ".sparse", &ok);
      if (!sparse) return ok;
      const std::string where = path + ".sparse";
      if (!integer(*sparse, "count", where, 1, kMaxInt)) return false;
      for (const char* part : {"indices", "values"}) {
        const JsonValue* block = object_field(*sparse, part, where + "." + part, &ok);
        if (!ok) return false;
        if (!block) continue;
        const std::string block_path = where + "." + part;
        if (!reference(*block, "bufferView", block_path + ".bufferView", "bufferViews") ||
            !integer(*block, "byteOffset", block_path, 0, kMaxInt) ||
            !integer(*block, "componentType", block_path, 0, kMaxInt)) {
          return false;
        }
      }
      return true;
    });
  }

  bool buffer_views() {
    return each_object("bufferViews", [&](const JsonValue& view, const std::string& path) {
      return reference(view, "buffer", path + ".buffer", "buffers") && integer(view, "byteOffset", path) &&
             integer(view, "byteLength", path, 1) && integer(view, "byteStride", path, 4, 252) &&
             integer(view, "target", path, 0, kMaxInt) && meshopt_extension(view, path);
    });
  }

  // The extension objects of `object` named `name`, nullptr when absent (check *error_ on nullptr).
  const JsonValue* extension(const JsonValue& object, const char* name, const std::string& path, bool* ok) {
    const JsonValue* extensions = object_field(object, "extensions", path + ".extensions", ok);
    if (!extensions) return nullptr;
    return object_field(*extensions, name, path + ".extensions." + name, ok);
  }

  // Extension fields tinygltf keeps as an int (a larger number would wrap unseen).
  bool meshopt_extension(const JsonValue& view, const std::string& path) {
    bool ok = true;
    const std::string where = path + ".extensions.EXT_meshopt_compression";
    const JsonValue* meshopt = extension(view, "EXT_meshopt_compression", path, &ok);
    if (!meshopt) return ok;
    return reference(*meshopt, "buffer", where + ".buffer", "buffers") &&
           integer(*meshopt, "byteOffset", where, 0, kMaxInt) && integer(*meshopt, "byteLength", where, 1, kMaxInt) &&
           integer(*meshopt, "byteStride", where, 1, kMaxInt) && integer(*meshopt, "count", where, 1, kMaxInt);
  }

  bool draco_extension(const JsonValue& primitive, const std::string& path) {
    bool ok = true;
    const std::string where = path + ".extensions.KHR_draco_mesh_compression";
    const JsonValue* draco = extension(primitive, "KHR_draco_mesh_compression", path, &ok);
    if (!draco) return ok;
    if (!reference(*draco, "bufferView", where + ".bufferView", "bufferViews")) return false;
    const JsonValue* attributes = object_field(*draco, "attributes", where + ".attributes", &ok);
    if (!attributes) return ok;
    for (const auto& [semantic, id] : attributes->object) {
      if (!whole(id, where + ".attributes." + semantic, 0, kMaxInt)) return false;
    }
    return true;
  }

  bool images() {
    return each_object("images", [&](const JsonValue& image, const std::string& path) {
      return reference(image, "bufferView", path + ".bufferView", "bufferViews");
    });
  }

  bool textures() {
    return each_object("textures", [&](const JsonValue& texture, const std::string& path) {
      return soft_reference(texture, "sampler", path + ".sampler") &&
             soft_reference(texture, "source", path + ".source");
    });
  }

  bool samplers() {
    return each_object("samplers", [&](const JsonValue& sampler, const std::string& path) {
      for (const char* key : {"magFilter", "minFilter", "wrapS", "wrapT"}) {
        if (!integer(sampler, key, path, 0, kMaxInt)) return false;
      }
      return true;
    });
  }

  bool texture_info(const JsonValue& object, const char* key, const std::string& path) {
    bool ok = true;
    const JsonValue* info = object_field(object, key, path + "." + key, &ok);
    if (!info) return ok;
    const std::string where = path + "." + key;
    return soft_reference(*info, "index", where + ".index") && integer(*info, "texCoord", where, 0, kMaxInt);
  }

  bool materials() {
    return each_object("materials", [&](const JsonValue& material, const std::string& path) {
      bool ok = true;
      if (const JsonValue* pbr = object_field(material, "pbrMetallicRoughness", path + ".pbrMetallicRoughness", &ok)) {
        const std::string where = path + ".pbrMetallicRoughness";
        if (!texture_info(*pbr, "baseColorTexture", where) || !texture_info(*pbr, "metallicRoughnessTexture", where))
          return false;
      }
      return ok && texture_info(material, "normalTexture", path) && texture_info(material, "occlusionTexture", path) &&
             texture_info(material, "emissiveTexture", path);
    });
  }

  bool skins() {
    return each_object("skins", [&](const JsonValue& skin, const std::string& path) {
      return reference(skin, "inverseBindMatrices", path + ".inverseBindMatrices", "accessors") &&
             reference(skin, "skeleton", path + ".skeleton", "nodes") &&
             reference_list(skin, "joints", path + ".joints", "nodes");
    });
  }

  bool animations() {
    return each_object("animations", [&](const JsonValue& animation, const std::string& path) {
      const JsonValue* samplers = array_field(animation, "samplers", path + ".samplers");
      const JsonValue* channels = samplers ? array_field(animation, "channels", path + ".channels") : nullptr;
      if (!channels) return false;
      for (std::size_t i = 0; i < samplers->array.size(); ++i) {
        const std::string where = path + ".samplers[" + std::to_string(i) + "]";
        const JsonValue& sampler = samplers->array[i];
        if (!sampler.is_object()) return fail(where + " is not an object");
        if (!reference(sampler, "input", where + ".input", "accessors") ||
            !reference(sampler, "output", where + ".output", "accessors")) {
          return false;
        }
      }
      for (std::size_t i = 0; i < channels->array.size(); ++i) {
        const std::string where = path + ".channels[" + std::to_string(i) + "]";
        const JsonValue& channel = channels->array[i];
        if (!channel.is_object()) return fail(where + " is not an object");
        if (const JsonValue* sampler = channel.find("sampler")) {
          if (!whole(*sampler, where + ".sampler", 0, kMaxInt)) return false;
          if (sampler->number >= static_cast<double>(samplers->array.size())) {
            return fail(where + ".sampler is " + count_text(sampler->number) + ", but the animation has " +
                        std::to_string(samplers->array.size()) + " samplers");
          }
        }
        bool ok = true;
        const JsonValue* target = object_field(channel, "target", where + ".target", &ok);
        if (!ok) return false;
        if (target && !reference(*target, "node", where + ".target.node", "nodes")) return false;
      }
      return true;
    });
  }

  const JsonValue& root_;
  std::string error_;
  JsonValue empty_;  // an empty array: what an absent list reads as
};

}  // namespace

Expected<void> check_document_integers(const JsonValue& root) {
  Checker checker(root);
  if (!checker.run()) return qv::fail(ErrorKind::bad_input, checker.error());
  return {};
}

}  // namespace qv
