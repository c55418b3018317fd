#include "gltf/document_precheck.h"

#include <cmath>
#include <cstdlib>

#include "gltf/document_integers.h"
#include "gltf/extension_support.h"
#include "json/json_parse.h"
#include "text/printable.h"

namespace qv {
namespace {

// Deep enough for any real glTF (extras included), shallow enough that no stack is at risk.
constexpr int kMaxJsonDepth = 64;

const char* const kBufferDataUriPrefixes[] = {"data:application/octet-stream;base64,",
                                              "data:application/gltf-buffer;base64,"};
// The data-URI media types tinygltf 2.7.0 decodes for images; others it would treat as a file name.
const char* const kImageDataUriPrefixes[] = {"data:image/png;base64,", "data:image/jpeg;base64,",
                                             "data:application/octet-stream;base64,", "data:image/bmp;base64,",
                                             "data:image/gif;base64,"};

bool is_base64_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
}

bool starts_with(const std::string& text, const char* prefix) {
  return text.compare(0, std::char_traits<char>::length(prefix), prefix) == 0;
}

// The payload after the prefix must be base64 with at most two '=' of padding at the end. Returns the
// decoded size, or an error naming the offending character's offset.
Expected<std::uint64_t> base64_size(const std::string& uri, size_t payload_start) {
  size_t end = uri.size();
  size_t padding = 0;
  while (end > payload_start && uri[end - 1] == '=' && padding < 2) {
    --end;
    ++padding;
  }
  for (size_t i = payload_start; i < end; ++i) {
    if (!is_base64_char(uri[i])) {
      const unsigned char c = static_cast<unsigned char>(uri[i]);
      std::string why = "the data URI is not valid base64 (";
      if (c >= 0x20 && c < 0x7f) {
        why += "character '" + std::string(1, static_cast<char>(c)) + "'";
      } else {
        why += "byte " + std::to_string(c);
      }
      why += " at offset " + std::to_string(i - payload_start) + " of the data)";
      return fail(ErrorKind::bad_input, why);
    }
  }
  const std::uint64_t n = end - payload_start;
  if (n % 4 == 1) {
    return fail(ErrorKind::bad_input, "the data URI is not valid base64 (its length leaves a dangling character)");
  }
  return 3 * (n / 4) + (n % 4 ? n % 4 - 1 : 0);
}

// A JSON number that is a non-negative integer no larger than 2^53 (beyond that doubles skip integers).
bool as_count(const JsonValue* value, std::uint64_t* out) {
  if (!value || !value->is_number()) return false;
  const double number = value->number;
  if (!(number >= 0.0) || number > 9007199254740992.0 || std::floor(number) != number) return false;
  *out = static_cast<std::uint64_t>(number);
  return true;
}

std::string quoted(const std::string& text) { return quoted_printable(text, 80); }

// The strings of root[key] (none when absent).
Expected<std::vector<std::string>> string_array(const JsonValue& root, const char* key) {
  std::vector<std::string> out;
  const JsonValue* list = root.find(key);
  if (!list) return out;
  if (!list->is_array()) {
    return fail(ErrorKind::bad_input, std::string(key) + " is not an array");
  }
  for (size_t i = 0; i < list->array.size(); ++i) {
    if (!list->array[i].is_string()) {
      return fail(ErrorKind::bad_input, std::string(key) + "[" + std::to_string(i) + "] is not a string");
    }
    out.push_back(list->array[i].string);
  }
  return out;
}

// {"extensions": {"EXT_meshopt_compression": {"fallback": true}}}
bool is_meshopt_fallback(const JsonValue& buffer) {
  const JsonValue* extensions = buffer.find("extensions");
  const JsonValue* meshopt = extensions ? extensions->find("EXT_meshopt_compression") : nullptr;
  const JsonValue* fallback = meshopt ? meshopt->find("fallback") : nullptr;
  return fallback && fallback->is_bool() && fallback->boolean;
}

}  // namespace

Expected<DocumentFacts> precheck_document(std::string_view json, const GlbChunks* glb, const ModelFolder& folder,
                                          std::uint64_t budget_bytes, std::vector<std::string>* warnings) {
  DocumentFacts facts;
  // A UTF-8 byte order mark is not JSON, but some exporters write one.
  if (json.size() >= 3 && json.compare(0, 3, "\xEF\xBB\xBF") == 0) json.remove_prefix(3);
  Expected<JsonValue> parsed = parse_json(json, kMaxJsonDepth);
  if (!parsed) {
    return fail(ErrorKind::bad_input, "JSON " + parsed.error().message);
  }
  const JsonValue& root = *parsed;
  if (!root.is_object()) {
    return fail(ErrorKind::bad_input, "the JSON document is not an object");
  }
  // Before any value is read: tinygltf keeps a repeated key's last value, every check here its first.
  if (const std::string repeated = first_repeated_key(root); !repeated.empty()) {
    return fail(ErrorKind::bad_input, repeated + ": the key appears twice in one object (which value is meant?)");
  }

  // --- asset ---
  const JsonValue* asset = root.find("asset");
  const JsonValue* version = asset ? asset->find("version") : nullptr;
  if (!version || !version->is_string()) {
    return fail(ErrorKind::bad_input, "asset.version is missing (is this a glTF 2.0 file?)");
  }
  if (version->string.compare(0, 2, "2.") != 0) {
    return fail(ErrorKind::bad_input, "asset.version is " + quoted(version->string) + "; quatview reads glTF 2.x");
  }
  if (const JsonValue* generator = asset->find("generator"); generator && generator->is_string()) {
    facts.generator = generator->string;
  }

  // --- every index, count, offset and length: tinygltf would read nonsense as a default ---
  if (Expected<void> integers = check_document_integers(root); !integers) return fail(integers.error());

  // --- extensions ---
  for (auto [key, list] : {std::pair{"extensionsUsed", &facts.extensions_used},
                           std::pair{"extensionsRequired", &facts.extensions_required}}) {
    Expected<std::vector<std::string>> names = string_array(root, key);
    if (!names) return fail(names.error());
    *list = std::move(*names);
  }
  for (const std::string& name : facts.extensions_required) {
    if (!extension_is_supported(name)) {
      return fail(ErrorKind::bad_input, "requires " + name + ", which quatview does not support");
    }
  }
  for (const std::string& name : facts.extensions_used) {
    if (!extension_is_supported(name)) warnings->push_back("uses " + name + ", which quatview ignores");
  }

  // --- buffers: sizes against the cap, URIs against the folder ---
  if (const JsonValue* buffers = root.find("buffers")) {
    if (!buffers->is_array()) {
      return fail(ErrorKind::bad_input, "buffers is not an array");
    }
    for (size_t i = 0; i < buffers->array.size(); ++i) {
      const std::string where = "buffers[" + std::to_string(i) + "]";
      const JsonValue& buffer = buffers->array[i];
      if (!buffer.is_object()) {
        return fail(ErrorKind::bad_input, where + " is not an object");
      }
      std::uint64_t byte_length = 0;
      if (!as_count(buffer.find("byteLength"), &byte_length) || byte_length == 0) {
        return fail(ErrorKind::bad_input, where + ".byteLength is missing or not a positive integer");
      }
      const JsonValue* uri_value = buffer.find("uri");
      // EXT_meshopt_compression's fallback buffer has no bytes in the file: decoding fills it. It is
      // allocated, so it is charged to the cap like a buffer that is read.
      if (!uri_value && is_meshopt_fallback(buffer)) {
        if (byte_length > budget_bytes - facts.buffer_bytes) {
          return fail(ErrorKind::bad_input, where + ".byteLength " + std::to_string(byte_length) +
                                                " exceeds the byte cap (" +
                                                std::to_string(budget_bytes - facts.buffer_bytes) + " bytes left)");
        }
        facts.buffer_bytes += byte_length;
        facts.fallback_buffers.push_back({i, byte_length});
        continue;
      }
      // A .glb's BIN chunk is inside the model file, which the cap already counted; only buffers read
      // from elsewhere are charged again.
      if (uri_value) {
        if (byte_length > budget_bytes - facts.buffer_bytes) {
          return fail(ErrorKind::bad_input, where + ".byteLength " + std::to_string(byte_length) +
                                                " exceeds the byte cap (" +
                                                std::to_string(budget_bytes - facts.buffer_bytes) + " bytes left)");
        }
        facts.buffer_bytes += byte_length;
      }
      if (!uri_value) {
        if (!glb || i != 0) {
          return fail(ErrorKind::bad_input,
                      where + " has no uri (only the first buffer of a .glb may use its BIN chunk)");
        }
        if (!glb->bin) {
          return fail(ErrorKind::bad_input, where + " has no uri and the GLB has no BIN chunk");
        }
        if (byte_length > glb->bin_size) {
          return fail(ErrorKind::bad_input, where + ".byteLength " + std::to_string(byte_length) +
                                                " is larger than the GLB BIN chunk (" + std::to_string(glb->bin_size) +
                                                " bytes)");
        }
        continue;
      }
      if (!uri_value->is_string()) {
        return fail(ErrorKind::bad_input, where + ".uri is not a string");
      }
      const std::string& uri = uri_value->string;
      if (is_data_uri(uri)) {
        facts.has_data_uri_buffers = true;
        size_t payload = 0;
        for (const char* prefix : kBufferDataUriPrefixes) {
          if (starts_with(uri, prefix)) payload = std::char_traits<char>::length(prefix);
        }
        if (payload == 0) {
          return fail(ErrorKind::bad_input, where +
                                                ".uri: a buffer data URI must be base64 application/octet-stream or "
                                                "application/gltf-buffer");
        }
        const Expected<std::uint64_t> decoded_size = base64_size(uri, payload);
        if (!decoded_size) return fail_with_prefix(where + ".uri: ", decoded_size.error());
        const std::uint64_t decoded = *decoded_size;
        if (decoded != byte_length) {
          return fail(ErrorKind::bad_input, where + ": the data URI holds " + std::to_string(decoded) +
                                                " bytes but byteLength is " + std::to_string(byte_length));
        }
        continue;
      }
      const Expected<std::uint64_t> file_size = folder.size_of_uri(uri);
      if (!file_size) return fail_with_prefix(where + ".uri " + quoted(uri) + ": ", file_size.error());
      const std::uint64_t size = *file_size;
      if (size != byte_length) {
        return fail(ErrorKind::bad_input, where + ": " + quoted(uri) + " has " + std::to_string(size) +
                                              " bytes but byteLength is " + std::to_string(byte_length));
      }
    }
  }

  // --- images: a bad image costs only its texture, except an empty data URI tinygltf cannot survive ---
  if (const JsonValue* images = root.find("images"); images && images->is_array()) {
    for (size_t i = 0; i < images->array.size(); ++i) {
      const std::string where = "images[" + std::to_string(i) + "]";
      const JsonValue* uri_value = images->array[i].find("uri");
      if (!uri_value || !uri_value->is_string()) continue;
      const std::string& uri = uri_value->string;
      if (is_data_uri(uri)) {
        size_t payload = 0;
        for (const char* prefix : kImageDataUriPrefixes) {
          if (starts_with(uri, prefix)) payload = std::char_traits<char>::length(prefix);
        }
        if (payload == 0) {
          warnings->push_back(where + ".uri: the data URI is not base64 PNG or JPEG; drawn untextured");
          continue;
        }
        if (payload >= uri.size() || !is_base64_char(uri[payload])) {
          return fail(ErrorKind::bad_input, where + ".uri: the data URI holds no base64 data");
        }
        continue;
      }
      if (Expected<std::uint64_t> size = folder.size_of_uri(uri); !size) {
        warnings->push_back(where + ".uri " + quoted(uri) + ": " + size.error().message + "; drawn untextured");
      }
    }
  }
  return facts;
}

}  // namespace qv
