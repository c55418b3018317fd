#!/usr/bin/env python3
"""Writes the hostile glTF corpus: files that lie, overflow, escape or nest, each with the wording its
error (or, for damage that costs only a texture or a primitive, its warning) must contain.

usage: make_hostile_corpus.py OUT_DIR
Writes OUT_DIR/models/*.gltf|*.glb, OUT_DIR/outside.bin (a file models must not reach) and
OUT_DIR/manifest.tsv with lines "file<TAB>error|warning<TAB>expected text".
"""
import base64
import json
import os
import struct
import sys
import zlib

OUT = sys.argv[1]
MODELS = os.path.join(OUT, "models")
os.makedirs(MODELS, exist_ok=True)
manifest = []

# A triangle: 3 float VEC3 positions (36 bytes), then 3 u16 indices (6 bytes + 2 padding).
POSITIONS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
INDICES = struct.pack("<3H", 0, 1, 2) + b"\0\0"
BIN = POSITIONS + INDICES  # 44 bytes


def base_doc(byte_length=len(BIN), uri=None):
    buffer = {"byteLength": byte_length}
    if uri is not None:
        buffer["uri"] = uri
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [buffer],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }


def pad4(data, fill=b" "):
    return data + fill * ((4 - len(data) % 4) % 4)


def glb_bytes(doc, bin_data=BIN, raw_json=None):
    text = pad4(raw_json if raw_json is not None else json.dumps(doc).encode())
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if bin_data is not None:
        chunks += struct.pack("<II", len(pad4(bin_data, b"\0")), 0x004E4942) + pad4(bin_data, b"\0")
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def write(name, data):
    with open(os.path.join(MODELS, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def case(name, kind, expected, data):
    write(name, data)
    manifest.append((name, kind, expected))


def gltf(doc):
    return json.dumps(doc)


def embedded(doc):
    """The document with its buffer as a data URI."""
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(BIN).decode()
    return gltf(doc)


def mutate(fn, data_uri=True):
    doc = base_doc()
    fn(doc)
    return embedded(doc) if data_uri else gltf(doc)


def png(width, height, rgba_rows=None, lie=None):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    w, h = lie if lie else (width, height)
    raw = b"".join(b"\0" + b"\xff\x00\x00\xff" * width for _ in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def png_solid(width, height):
    """A one-colour RGBA PNG of any size, compressed row by row (an 8192² one is about 260 KB)."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    row = b"\0" + b"\x80\x80\xff\xff" * width
    packer = zlib.compressobj(9)
    idat = b"".join(packer.compress(row) for _ in range(height)) + packer.flush()
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", idat) + chunk(b"IEND", b""))


def shared_image(count, image_bytes):
    """A .glb of `count` textures and materials that all use one image from the BIN chunk."""
    doc = json.loads(textured(image_bytes)[20:20 + struct.unpack("<I", textured(image_bytes)[12:16])[0]])
    doc["textures"] = [{"source": 0} for _ in range(count)]
    doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": i}}} for i in range(count)]
    return glb_bytes(doc, BIN + image_bytes)


def textured(image_bytes=None, image_uri=None, texture_index=0):
    """A .glb whose material samples one image, from the BIN chunk or a URI."""
    doc = base_doc()
    data = BIN
    if image_bytes is not None:
        doc["bufferViews"].append({"buffer": 0, "byteOffset": len(BIN), "byteLength": len(image_bytes)})
        doc["images"] = [{"bufferView": 2, "mimeType": "image/png"}]
        data = BIN + image_bytes
        doc["buffers"][0]["byteLength"] = len(data)
    else:
        doc["images"] = [{"uri": image_uri}]
    doc["textures"] = [{"source": 0}]
    doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": texture_index}}}]
    doc["meshes"][0]["primitives"][0]["material"] = 0
    return glb_bytes(doc, data)


with open(os.path.join(OUT, "outside.bin"), "wb") as f:
    f.write(BIN)
write("triangle.bin", BIN)
write("short.bin", BIN[:40])

# --- GLB container ---
good = glb_bytes(base_doc())
case("glb_truncated_header.glb", "error", "GLB header is truncated", good[:6])
case("glb_version_1.glb", "error", "GLB version 1 is not supported", good[:4] + struct.pack("<I", 1) + good[8:])
case("glb_length_too_big.glb", "error", "GLB header declares %d bytes but the file has %d" % (len(good) + 100, len(good)),
     good[:8] + struct.pack("<I", len(good) + 100) + good[12:])
case("glb_length_too_small.glb", "error", "GLB header declares 20 bytes", good[:8] + struct.pack("<I", 20) + good[12:])
case("glb_truncated_file.glb", "error", "GLB header declares %d bytes but the file has 100" % len(good), good[:100])
json_len = struct.unpack("<I", good[12:16])[0]
case("glb_json_chunk_lies.glb", "error", "GLB chunk 0 declares 100000 bytes",
     good[:12] + struct.pack("<I", 100000) + good[16:])
case("glb_first_chunk_bin.glb", "error", "the first chunk must be JSON",
     good[:16] + struct.pack("<I", 0x004E4942) + good[20:])
case("glb_chunk_header_truncated.glb", "error", "GLB chunk 0 header is truncated",
     struct.pack("<4sII", b"glTF", 2, 16) + b"\0\0\0\0")
case("glb_json_chunk_empty.glb", "error", "GLB JSON chunk is empty",
     struct.pack("<4sIIII", b"glTF", 2, 20, 0, 0x4E4F534A))
bin_at = 20 + json_len
wrapped = bytearray(good)
wrapped[bin_at:bin_at + 4] = struct.pack("<I", 0xFFFFFFFC)  # 32-bit sums wrap; ours do not
case("glb_bin_length_wraps.glb", "error", "GLB chunk 1 declares 4294967292 bytes", bytes(wrapped))
unpadded = bytearray(good)
unpadded[bin_at:bin_at + 4] = struct.pack("<I", 43)
case("glb_bin_unpadded.glb", "error", "is not a multiple of 4", bytes(unpadded))
case("glb_buffer_longer_than_bin.glb", "error", "buffers[0].byteLength 4000 is larger than the GLB BIN chunk (44 bytes)",
     glb_bytes(base_doc(4000)))
case("glb_no_bin_chunk.glb", "error", "buffers[0] has no uri and the GLB has no BIN chunk", glb_bytes(base_doc(), None))

# --- JSON ---
case("not_json.gltf", "error", "JSON line 1, column 1", "hello, I am not JSON")
case("json_truncated.gltf", "error", "JSON line 1", gltf(base_doc())[:50])
case("deep_nesting.gltf", "error", "nesting deeper than 64",
     '{"asset": {"version": "2.0"}, "extras": ' + "[" * 100000 + "]" * 100000 + "}")
case("deep_nesting.glb", "error", "nesting deeper than 64",
     glb_bytes(None, BIN, b'{"asset":{"version":"2.0"},"extras":' + b"[" * 50000 + b"]" * 50000 + b"}"))
case("json_array.gltf", "error", "the JSON document is not an object", "[1, 2, 3]")
case("no_asset.gltf", "error", "asset.version is missing", '{"meshes": []}')
case("version_1.gltf", "error", "asset.version is '1.0'; quatview reads glTF 2.x",
     '{"asset": {"version": "1.0"}}')
case("basisu_required.gltf", "error", "requires KHR_texture_basisu, which quatview does not support",
     mutate(lambda d: d.update(extensionsUsed=["KHR_texture_basisu"], extensionsRequired=["KHR_texture_basisu"])))
case("webp_required.glb", "error", "requires EXT_texture_webp, which quatview does not support",
     glb_bytes(dict(base_doc(), extensionsUsed=["EXT_texture_webp"], extensionsRequired=["EXT_texture_webp"])))
case("used_extension.gltf", "warning", "uses KHR_materials_variants, which quatview ignores",
     mutate(lambda d: d.update(extensionsUsed=["KHR_materials_variants"])))

# --- buffers ---
case("huge_byte_length.glb", "error", "buffers[0].byteLength 1000000000000000 is larger than the GLB BIN chunk (44 bytes)",
     glb_bytes(base_doc(10 ** 15)))
case("byte_length_2p53.gltf", "error", "buffers[0].byteLength 9007199254740992 exceeds the byte cap",
     gltf(base_doc(2 ** 53, "triangle.bin")))
case("byte_length_negative.gltf", "error", "buffers[0].byteLength is missing or not a positive integer",
     gltf(base_doc(-44, "triangle.bin")))
case("byte_length_fraction.gltf", "error", "buffers[0].byteLength is missing or not a positive integer",
     gltf(base_doc(43.5, "triangle.bin")))
case("bad_base64.gltf", "error", "buffers[0].uri: the data URI is not valid base64 (character '!' at offset 8",
     gltf(base_doc(44, "data:application/octet-stream;base64,AAAAAAAA!!!!")))
case("data_uri_too_short.gltf", "error", "buffers[0]: the data URI holds 30 bytes but byteLength is 44",
     gltf(base_doc(44, "data:application/octet-stream;base64," + base64.b64encode(BIN[:30]).decode())))
case("data_uri_wrong_type.gltf", "error", "a buffer data URI must be base64",
     gltf(base_doc(44, "data:text/html,<script>")))
case("uri_traversal.gltf", "error", "buffers[0].uri '../outside.bin': leaves the model's folder",
     gltf(base_doc(44, "../outside.bin")))
case("uri_percent_traversal.gltf", "error", "leaves the model's folder", gltf(base_doc(44, "%2e%2e/outside.bin")))
case("uri_absolute.gltf", "error", "absolute paths are refused",
     gltf(base_doc(44, os.path.abspath(os.path.join(OUT, "outside.bin")))))
case("uri_file_scheme.gltf", "error", "the URI scheme 'file:' is refused", gltf(base_doc(44, "file:///etc/passwd")))
case("uri_http.gltf", "error", "the URI scheme 'http:' is refused", gltf(base_doc(44, "http://example.com/a.bin")))
case("uri_missing_file.gltf", "error", "buffers[0].uri 'nothing%20here.bin': file not found",
     gltf(base_doc(44, "nothing%20here.bin")))
case("uri_bad_escape.gltf", "error", "malformed percent escape", gltf(base_doc(44, "tri%zzangle.bin")))
case("bin_size_mismatch.gltf", "error", "buffers[0]: 'short.bin' has 40 bytes but byteLength is 44",
     gltf(base_doc(44, "short.bin")))
case("buffer_without_uri.gltf", "error", "buffers[0] has no uri", gltf(base_doc(44)))

# --- bufferViews ---
case("view_past_buffer.gltf", "error", "bufferViews[1] ends 4 bytes past buffer 0",
     mutate(lambda d: d["bufferViews"][1].update(byteLength=12)))
case("view_offset_2p53.gltf", "error", "bufferViews[0].byteOffset is 9007199254741000; it must be a whole number from 0 to 9007199254740991",
     mutate(lambda d: d["bufferViews"][0].update(byteOffset=2 ** 53 + 8)))
case("view_offset_2p32.glb", "error", "bufferViews[0] ends 4294967296 bytes past buffer 0",
     glb_bytes(dict(base_doc(), bufferViews=[{"buffer": 0, "byteOffset": 2 ** 32 + 8, "byteLength": 36},
                                             {"buffer": 0, "byteOffset": 36, "byteLength": 6}])))
case("view_stride_3.gltf", "error", "bufferViews[0].byteStride is 3; it must be a whole number from 4 to 252",
     mutate(lambda d: d["bufferViews"][0].update(byteStride=3)))
case("view_bad_buffer.gltf", "error", "bufferViews[0].buffer: buffer 5 does not exist (1 buffers)",
     mutate(lambda d: d["bufferViews"][0].update(buffer=5)))

# --- accessors ---
A = "meshes[0].primitives[0].attributes.POSITION: accessor 0"
case("accessor_million_over_36_bytes.gltf", "error", A + " ends 11999964 bytes past bufferView 0",
     mutate(lambda d: d["accessors"][0].update(count=1000000)))
case("accessor_offset_2p32.gltf", "error", A + " ends 4294967296 bytes past bufferView 0",
     mutate(lambda d: d["accessors"][0].update(byteOffset=2 ** 32)))
case("accessor_offset_2p53.gltf", "error", "accessors[0].byteOffset is 9007199254740992; it must be a whole number from 0 to 9007199254740991",
     mutate(lambda d: d["accessors"][0].update(byteOffset=2 ** 53)))
# 0x15555556 * 12 = 2^32 + 8 wraps to 8 in 32 bits, so a 32-bit check would pass it; 2^32 + 8 - 36 past.
case("accessor_count_wraps_32.gltf", "error", A + " ends 4294967268 bytes past bufferView 0",
     mutate(lambda d: d["accessors"][0].update(count=0x15555556)))
case("accessor_count_2p40.gltf", "error", A + " has count 1099511627776, over 2^32",
     mutate(lambda d: d["accessors"][0].update(count=2 ** 40)))
case("accessor_misaligned.gltf", "error", A + " byteOffset 2 is not a multiple of its 4-byte component",
     mutate(lambda d: d["accessors"][0].update(byteOffset=2)))
case("accessor_stride_too_small.gltf", "error", A + " has 12-byte elements but bufferView 0's byteStride is 8",
     mutate(lambda d: d["bufferViews"][0].update(byteStride=8)))
case("accessor_missing.gltf", "error", "attributes.POSITION: accessor 9 does not exist (2 accessors)",
     mutate(lambda d: d["meshes"][0]["primitives"][0]["attributes"].update(POSITION=9)))
case("accessor_bad_view.gltf", "error", "accessors[0].bufferView: bufferView 7 does not exist (2 bufferViews)",
     mutate(lambda d: d["accessors"][0].update(bufferView=7)))
case("accessor_count_zero.gltf", "error", "accessors[0].count is 0; it must be a whole number from 1 to 9007199254740991",
     mutate(lambda d: d["accessors"][0].update(count=0)))
case("position_vec2.gltf", "error", A + " is VEC2, but POSITION must be VEC3",
     mutate(lambda d: d["accessors"][0].update(type="VEC2")))
case("position_short_unquantized.gltf", "error", "which POSITION cannot have without KHR_mesh_quantization",
     mutate(lambda d: d["accessors"][0].update(componentType=5122, count=3)))
case("normalized_float.gltf", "error", A + " is normalized float, which glTF does not allow",
     mutate(lambda d: d["accessors"][0].update(normalized=True)))
case("float_indices.gltf", "error",
     "meshes[0].primitives[0].indices: accessor 0 is float VEC3, but indices must be unsigned byte, short or int SCALAR",
     mutate(lambda d: d["meshes"][0]["primitives"][0].update(indices=0)))
bad_index = BIN[:36] + struct.pack("<3H", 0, 1, 7) + b"\0\0"
case("index_out_of_range.gltf", "error",
     "meshes[0].primitives[0].indices: index 7 at position 2 is not below the vertex count 3",
     gltf(base_doc(44, "data:application/octet-stream;base64," + base64.b64encode(bad_index).decode())))
case("count_mismatch.gltf", "error", "attributes.NORMAL: accessor 2 has 2 elements but POSITION has 3",
     mutate(lambda d: (d["accessors"].append({"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"}),
                       d["meshes"][0]["primitives"][0]["attributes"].update(NORMAL=2))))
case("no_position.gltf", "error", "meshes[0].primitives[0] has no POSITION attribute",
     mutate(lambda d: d["meshes"][0]["primitives"][0].update(attributes={"NORMAL": 0})))
nan_bin = struct.pack("<9f", 0, 0, 0, float("nan"), 0, 0, 0, 1, 0) + INDICES
case("nan_position.gltf", "error", "attributes.POSITION: element 1 is not finite",
     gltf(base_doc(44, "data:application/octet-stream;base64," + base64.b64encode(nan_bin).decode())))


def sparse(indices, count=1, values_view=0):
    def fn(d):
        # Sparse indices as u16 in view 1 (the index view holds 0, 1, 2 unless replaced).
        d["accessors"][0]["sparse"] = {"count": count,
                                       "indices": {"bufferView": 1, "componentType": 5123},
                                       "values": {"bufferView": values_view}}
    doc = base_doc()
    fn(doc)
    data = POSITIONS + struct.pack("<3H", *indices) + b"\0\0"
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    return gltf(doc)


case("sparse_index_out_of_range.gltf", "error", A + " sparse index 5 at position 0 is not below count 3",
     sparse((5, 0, 0)))
case("sparse_not_increasing.gltf", "error", A + " sparse indices are not strictly increasing at position 1",
     sparse((1, 1, 2), count=2))
case("sparse_count_too_big.gltf", "error", A + " sparse.count 10 is not in [1, 3]", sparse((0, 1, 2), count=10))

# --- nodes and scenes ---
case("node_cycle.gltf", "error", "is its own ancestor (the node hierarchy has a cycle)",
     mutate(lambda d: d.update(nodes=[{"mesh": 0}, {"children": [2]}, {"children": [1]}])))
case("node_self_child.gltf", "error", "nodes[1] is its own child",
     mutate(lambda d: d.update(nodes=[{"mesh": 0}, {"children": [1]}])))
case("node_two_parents.gltf", "error", "nodes[2] has two parents: nodes[0] and nodes[1]",
     mutate(lambda d: d.update(nodes=[{"children": [2]}, {"children": [2]}, {"mesh": 0}],
                               scenes=[{"nodes": [0, 1]}])))
case("scene_root_has_parent.gltf", "error", "scenes[0].nodes: node 1 is a child of node 0, not a root",
     mutate(lambda d: d.update(nodes=[{"children": [1]}, {"mesh": 0}], scenes=[{"nodes": [0, 1]}])))
case("scene_missing.gltf", "error", "scene: scene 3 does not exist (1 scenes)", mutate(lambda d: d.update(scene=3)))
case("node_bad_mesh.gltf", "error", "nodes[0].mesh: mesh 4 does not exist (1 meshes)",
     mutate(lambda d: d["nodes"][0].update(mesh=4)))
case("node_bad_child.gltf", "error", "nodes[0].children[0]: node 9 does not exist (1 nodes)",
     mutate(lambda d: d["nodes"][0].update(children=[9])))
case("primitive_bad_material.gltf", "error", "meshes[0].primitives[0].material: material 2 does not exist (0 materials)",
     mutate(lambda d: d["meshes"][0]["primitives"][0].update(material=2)))
case("rotation_zero.gltf", "error", "nodes[0].rotation is the zero quaternion",
     mutate(lambda d: d["nodes"][0].update(rotation=[0, 0, 0, 0])))
case("matrix_15.gltf", "error", "nodes[0].matrix has 15 numbers, needs 16",
     mutate(lambda d: d["nodes"][0].update(matrix=[1] * 15)))
case("deep_hierarchy.gltf", "warning", "",  # 100,000 nested nodes: walked without recursion
     mutate(lambda d: d.update(nodes=[{"children": [i + 1]} for i in range(99999)] + [{"mesh": 0}])))

# --- caps ---
case("cap_vertices.gltf", "error", "the scene has 100000000 vertices, over the cap of 67108864",
     mutate(lambda d: (d["accessors"][0].update(count=100000000), d["accessors"][0].pop("bufferView"))))

# --- a key twice in one object: tinygltf reads the last value, a check that reads the first is fooled ---
case("duplicate_count.gltf", "error", "accessors[1].count: the key appears twice in one object",
     embedded(base_doc()).replace('"count": 3, "type": "SCALAR"', '"count": 3, "count": 4294967295, "type": "SCALAR"'))
case("duplicate_key_escaped.gltf", "error", "meshes[0].primitives[0].attributes.POSITION: the key appears twice",
     embedded(base_doc()).replace('"POSITION": 0', '"POSITION": 0, "POSIT\\u0049ON": 0'))
# --- damage that costs a part, not the model ---
case("texture_corrupt.glb", "warning", "images[0]: not a PNG or JPEG image that decodes; drawn untextured",
     textured(image_bytes=b"\x89PNG\r\n\x1a\nthis is not a png at all"))
case("texture_huge_header.glb", "warning", "the image is 10000 x 10000 pixels, over the cap of 67108864",
     textured(image_bytes=png(2, 2, lie=(10000, 10000))))
case("texture_traversal.glb", "warning", "images[0].uri '../outside.bin': leaves the model's folder; drawn untextured",
     textured(image_uri="../outside.bin"))
case("texture_missing.glb", "warning", "images[0].uri 'missing.png': file not found; drawn untextured",
     textured(image_uri="missing.png"))
case("texture_bad_index.glb", "warning", "baseColorTexture: texture 7 does not exist (1 textures); drawn untextured",
     textured(image_bytes=png(2, 2), texture_index=7))
# 40 textures of one 8192² image: one decode (256 MiB), not forty (10 GiB).
case("texture_shared_8192.glb", "warning", "", shared_image(40, png_solid(8192, 8192)))
case("image_data_uri_empty.gltf", "error", "images[0].uri: the data URI holds no base64 data",
     mutate(lambda d: d.update(images=[{"uri": "data:image/png;base64,"}])))
case("lines_too_short.gltf", "warning", "meshes[0].primitives[1]: line strip with too few vertices (1); skipped",
     mutate(lambda d: d["meshes"][0]["primitives"].append({"attributes": {"POSITION": 0}, "indices": 2, "mode": 3})
            or d["accessors"].append({"bufferView": 1, "componentType": 5123, "count": 1, "type": "SCALAR"})))


# --- compressed streams (EXT_meshopt_compression, KHR_draco_mesh_compression): refused by name ---
def meshopt(stream=b"\xa0" + bytes(range(1, 40)), **ext_changes):
    """The triangle with its positions in a meshopt stream decoding into a fallback buffer."""
    doc = base_doc(len(BIN) + len(pad4(stream, b"\0")))
    doc["extensionsUsed"] = doc["extensionsRequired"] = ["EXT_meshopt_compression"]
    doc["buffers"].append({"byteLength": 36, "extensions": {"EXT_meshopt_compression": {"fallback": True}}})
    ext = {"buffer": 0, "byteOffset": len(BIN), "byteLength": len(stream), "byteStride": 12,
           "mode": "ATTRIBUTES", "count": 3}
    ext.update(ext_changes)
    doc["bufferViews"][0] = {"buffer": 1, "byteOffset": 0, "byteLength": 36, "byteStride": 12,
                             "extensions": {"EXT_meshopt_compression": ext}}
    return glb_bytes(doc, BIN + pad4(stream, b"\0"))


case("meshopt_garbage.glb", "error",
     "meshes[0].primitives[0].attributes.POSITION: bufferViews[0].extensions.EXT_meshopt_compression: "
     "the ATTRIBUTES stream does not decode", meshopt())
case("meshopt_filter.glb", "error", 'filter "BOGUS" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL',
     meshopt(filter="BOGUS"))
case("meshopt_mode.glb", "error", 'mode "QUADS" is not ATTRIBUTES, TRIANGLES or INDICES', meshopt(mode="QUADS"))
case("meshopt_stride.glb", "error", "byteStride 6 is not a multiple of 4 in [4, 256]", meshopt(byteStride=6))
case("meshopt_past_buffer.glb", "error", "the compressed 4000 bytes at offset 44 end past buffer 0",
     meshopt(byteLength=4000))
case("meshopt_count.glb", "error", "count 4 x byteStride 12 = 48 bytes, more than the bufferView's byteLength 36",
     meshopt(count=4))
case("meshopt_huge_offset.glb", "error", "it must be a whole number from 0 to 2147483647",
     meshopt(byteOffset=2 ** 40))


def draco(stream, index_count=3):
    doc = base_doc(len(BIN) + len(pad4(stream, b"\0")))
    doc["extensionsUsed"] = doc["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    doc["bufferViews"].append({"buffer": 0, "byteOffset": len(BIN), "byteLength": len(stream)})
    doc["accessors"] = [{"componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                        {"componentType": 5125, "count": index_count, "type": "SCALAR"}]
    doc["meshes"][0]["primitives"][0]["extensions"] = {
        "KHR_draco_mesh_compression": {"bufferView": 2, "attributes": {"POSITION": 0}}}
    return glb_bytes(doc, BIN + pad4(stream, b"\0"))


case("draco_garbage.glb", "error", "meshes[0].primitives[0]: KHR_draco_mesh_compression: the stream does not decode",
     draco(b"DRACO\x02\x02\x01" + bytes(range(7, 90))))
case("draco_not_draco.glb", "error", "meshes[0].primitives[0]: KHR_draco_mesh_compression: the stream does not decode",
     draco(b"hello, not draco"))


def varint(value):
    out = b""
    while True:
        out += bytes([(value & 0x7F) | (0x80 if value > 0x7F else 0)])
        value >>= 7
        if not value:
            return out


def draco_header(method, faces, vertices):
    """A Draco 2.2 mesh header declaring these counts (libdraco sizes its tables from them), then junk."""
    head = b"DRACO\x02\x02\x01" + bytes([method]) + b"\0\0"
    if method == 0:  # sequential: faces, points
        return head + varint(faces) + varint(vertices) + bytes(64)
    # edgebreaker: traversal, vertices, faces, attribute data, symbols, split symbols
    return head + b"\0" + varint(vertices) + varint(faces) + b"\0" + varint(faces) + b"\0" + bytes(64)


case("draco_header_faces.glb", "error",
     "KHR_draco_mesh_compression: the stream declares 100000000 triangles (300000000 indices) but the indices "
     "accessor 1 has 3", draco(draco_header(1, 10 ** 8, 3)))
case("draco_header_points.glb", "error",
     "KHR_draco_mesh_compression: the stream declares 1000 vertices but POSITION's accessor 0 has 3",
     draco(draco_header(0, 1, 1000)))
case("draco_header_bomb.glb", "error", "the stream declares 1000000 triangles and 3 vertices in 85 bytes, "
     "more than 256 per byte", draco(draco_header(1, 10 ** 6, 3), index_count=3 * 10 ** 6))
case("draco_header_metadata.glb", "error", "the stream does not decode (the Draco metadata does not parse)",
     draco(b"DRACO\x02\x02\x01\x01\x00\x80" + varint(1) + varint(0) + varint(300)))
case("texture_transform_overflow.glb", "warning",
     "baseColorTexture.extensions.KHR_texture_transform is not finite numbers; drawn untextured",
     glb_bytes(dict(json.loads(textured(png(1, 1))[20:20 + struct.unpack("<I", textured(png(1, 1))[12:16])[0]]),
                    materials=[{"pbrMetallicRoughness": {"baseColorTexture": {
                        "index": 0, "extensions": {"KHR_texture_transform": {"scale": [1e39, 1]}}}}}]),
               BIN + png(1, 1)))

with open(os.path.join(OUT, "manifest.tsv"), "w") as f:
    for name, kind, expected in manifest:
        f.write("%s\t%s\t%s\n" % (name, kind, expected))
print("wrote %d hostile files to %s" % (len(manifest), MODELS))
