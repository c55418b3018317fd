// gltf_builder.h: writes small glTF files for tests: raw bytes go into one buffer (a data URI or a .bin
// beside the .gltf), and the caller writes the rest of the JSON with the accessor indices it got back.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace qv::test {

class GltfBuilder {
 public:
  // Appends `data` 4-byte aligned as its own bufferView and an accessor over it; returns the accessor.
  template <typename T>
  int accessor(const std::vector<T>& data, int component_type, const char* type, std::size_t count,
               bool normalized = false) {
    while (bytes_.size() % 4) bytes_.push_back(0);
    const std::size_t offset = bytes_.size();
    bytes_.resize(offset + data.size() * sizeof(T));
    std::memcpy(bytes_.data() + offset, data.data(), data.size() * sizeof(T));
    views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                     ",\"byteLength\":" + std::to_string(data.size() * sizeof(T)) + "}");
    accessors_.push_back("{\"bufferView\":" + std::to_string(views_.size() - 1) + ",\"componentType\":" +
                         std::to_string(component_type) + ",\"count\":" + std::to_string(count) + ",\"type\":\"" +
                         type + "\"" + (normalized ? ",\"normalized\":true" : "") + "}");
    return int(accessors_.size() - 1);
  }
  // An accessor given as raw JSON (e.g. sparse ones); returns its index.
  int raw_accessor(const std::string& json) {
    accessors_.push_back(json);
    return int(accessors_.size() - 1);
  }
  int view_count() const { return int(views_.size()); }

  // `body` holds the document's other members ("scenes": ..., "nodes": ..., "meshes": ...).
  // bin_name empty: the buffer is a data URI; otherwise it is written beside the .gltf under that name
  // and referenced as bin_uri.
  void write(const std::string& path, const std::string& body, const std::string& bin_name = "",
             const std::string& bin_uri = "") const {
    std::string uri;
    if (bin_name.empty()) {
      uri = "data:application/octet-stream;base64," + base64(bytes_);
    } else {
      const std::string folder = path.substr(0, path.find_last_of('/') + 1);
      std::ofstream(folder + bin_name, std::ios::binary)
          .write(reinterpret_cast<const char*>(bytes_.data()), std::streamsize(bytes_.size()));
      uri = bin_uri;
    }
    std::string json = "{\"asset\":{\"version\":\"2.0\"}," + body +
                       ",\"buffers\":[{\"byteLength\":" + std::to_string(bytes_.size()) + ",\"uri\":\"" + uri +
                       "\"}],\"bufferViews\":[" + join(views_) + "],\"accessors\":[" + join(accessors_) + "]}";
    std::ofstream(path, std::ios::binary) << json;
  }

 private:
  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
    return out;
  }
  static std::string base64(const std::vector<std::uint8_t>& data) {
    static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < data.size(); i += 3) {
      const std::uint32_t n = std::uint32_t(data[i]) << 16 | (i + 1 < data.size() ? data[i + 1] << 8 : 0) |
                              (i + 2 < data.size() ? data[i + 2] : 0);
      out += kAlphabet[n >> 18 & 63];
      out += kAlphabet[n >> 12 & 63];
      out += i + 1 < data.size() ? kAlphabet[n >> 6 & 63] : '=';
      out += i + 2 < data.size() ? kAlphabet[n & 63] : '=';
    }
    return out;
  }

  std::vector<std::uint8_t> bytes_;
  std::vector<std::string> views_;
  std::vector<std::string> accessors_;
};

// A 1x1 opaque white PNG as a data URI.
inline const char* const kWhitePngUri =
    "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8/5+hHgAHggJ/"
    "PchI7wAAAABJRU5ErkJggg==";

// A triangle with TEXCOORD_0 drawn with material 0, written to `path`; `members` completes the document
// ("\"images\":[...],\"textures\":[...],\"materials\":[...]").
inline void write_textured_triangle(const std::string& path, const std::string& members) {
  GltfBuilder b;
  const int pos = b.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, 5126, "VEC3", 3);
  const int uv = b.accessor(std::vector<float>{0, 0, 1, 0, 0, 1}, 5126, "VEC2", 3);
  b.write(path,
          "\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[{"
          "\"attributes\":{\"POSITION\":" +
              std::to_string(pos) + ",\"TEXCOORD_0\":" + std::to_string(uv) + "},\"material\":0}]}]," + members);
}

// A fresh empty folder under the system temp folder.
inline std::string temp_folder(const std::string& name) {
  const std::string path = std::string(::testing::TempDir()) + "quatview_gltf_" + name;
  std::system(("rm -rf '" + path + "' && mkdir -p '" + path + "'").c_str());
  return path;
}

}  // namespace qv::test
