// The counts read from a Draco stream's header before decoding, against libdraco itself: meshes encoded
// here by libdraco's encoder (sequential and edgebreaker, with and without metadata: entries, nested
// sub-metadata, attribute metadata) must give the triangles libdraco then decodes and, for sequential
// streams, its points (edgebreaker's vertices are at most its points). Every prefix of a stream is read
// without reading past it. libdraco comes through the gltf library (see src/gltf/CMakeLists.txt).
#include "gltf/draco_header.h"

#include <memory>
#include <vector>

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/metadata/geometry_metadata.h>
#include <gtest/gtest.h>

namespace qv {
namespace {

// An n x n grid of quads, two triangles each, positions only.
std::unique_ptr<draco::Mesh> grid(int n, bool metadata) {
  auto mesh = std::make_unique<draco::Mesh>();
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false, 12, 0);
  const int points = (n + 1) * (n + 1);
  mesh->set_num_points(std::uint32_t(points));
  const int attribute = mesh->AddAttribute(position, true, std::uint32_t(points));
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const float value[3] = {float(x), float(y), float((x * y) % 3)};
      mesh->attribute(attribute)->SetAttributeValue(draco::AttributeValueIndex(y * (n + 1) + x), value);
    }
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      mesh->AddFace({draco::PointIndex(a), draco::PointIndex(b), draco::PointIndex(d)});
      mesh->AddFace({draco::PointIndex(a), draco::PointIndex(d), draco::PointIndex(c)});
    }
  if (metadata) {
    auto geometry = std::make_unique<draco::GeometryMetadata>();
    geometry->AddEntryString("name", "grid");
    geometry->AddEntryIntArray("sizes", {1, 2, 3});
    for (const char* child : {"first", "second"}) {
      auto sub = std::make_unique<draco::Metadata>();
      sub->AddEntryDouble("weight", 0.5);
      auto grandchild = std::make_unique<draco::Metadata>();
      grandchild->AddEntryInt("depth", 2);
      sub->AddSubMetadata("inner", std::move(grandchild));
      geometry->AddSubMetadata(child, std::move(sub));
    }
    mesh->AddMetadata(std::move(geometry));
    auto positions = std::make_unique<draco::AttributeMetadata>();
    positions->AddEntryString("unit", "metre");
    mesh->AddAttributeMetadata(attribute, std::move(positions));
  }
  return mesh;
}

std::vector<char> encode(const draco::Mesh& mesh, int method) {
  draco::Encoder encoder;
  encoder.SetEncodingMethod(method);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 11);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  EXPECT_TRUE(status.ok()) << status.error_msg_string();
  return *buffer.buffer();
}

TEST(DracoHeader, CountsAreTheOnesLibdracoDecodes) {
  for (const bool metadata : {false, true}) {
    for (const int method : {draco::MESH_SEQUENTIAL_ENCODING, draco::MESH_EDGEBREAKER_ENCODING}) {
      const std::unique_ptr<draco::Mesh> source = grid(7, metadata);
      const std::vector<char> stream = encode(*source, method);
      draco::DecoderBuffer buffer;
      buffer.Init(stream.data(), stream.size());
      draco::Decoder decoder;
      auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
      ASSERT_TRUE(decoded.ok()) << decoded.status().error_msg_string();
      const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
      ASSERT_EQ(mesh->metadata() != nullptr, metadata);
      const Expected<DracoCounts> counts =
          read_draco_counts(reinterpret_cast<const std::uint8_t*>(stream.data()), stream.size());
      ASSERT_TRUE(counts.has_value()) << counts.error().message << " (method " << method << ")";
      EXPECT_EQ(counts->edgebreaker, method == draco::MESH_EDGEBREAKER_ENCODING);
      EXPECT_EQ(counts->faces, mesh->num_faces()) << "method " << method << ", metadata " << metadata;
      EXPECT_EQ(mesh->num_faces(), 7u * 7u * 2u);
      if (counts->edgebreaker) {
        EXPECT_LE(counts->vertices, mesh->num_points());
        EXPECT_GT(counts->vertices, 0u);
      } else {
        EXPECT_EQ(counts->vertices, mesh->num_points());
      }
    }
  }
}

TEST(DracoHeader, EveryPrefixOfAStreamIsReadWithinIt) {
  for (const int method : {draco::MESH_SEQUENTIAL_ENCODING, draco::MESH_EDGEBREAKER_ENCODING}) {
    const std::vector<char> stream = encode(*grid(3, true), method);
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(stream.data());
    std::size_t first_complete = 0;
    for (std::size_t size = 0; size <= stream.size(); ++size) {
      // A copy of exactly `size` bytes, so a read past it is a heap overflow AddressSanitizer reports.
      const std::vector<std::uint8_t> prefix(bytes, bytes + size);
      const Expected<DracoCounts> counts = read_draco_counts(prefix.data(), prefix.size());
      if (counts && first_complete == 0) first_complete = size;
      if (!counts) {
        EXPECT_EQ(first_complete, 0u) << "a longer prefix failed after a shorter one read: " << size;
      }
    }
    EXPECT_GT(first_complete, 11u);  // past "DRACO", the versions, type, method and flags
  }
}

TEST(DracoHeader, WhatIsNotATriangleMeshIsRefusedByName) {
  const std::uint8_t point_cloud[] = {'D', 'R', 'A', 'C', 'O', 2, 2, 0, 0, 0, 0, 1, 1};
  const Expected<DracoCounts> refused = read_draco_counts(point_cloud, sizeof point_cloud);
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().message.find("not a triangle mesh"), std::string::npos) << refused.error().message;
  const std::uint8_t other[] = {'D', 'R', 'A', 'C', 'X', 2, 2, 1, 0, 0, 0, 1, 1};
  EXPECT_EQ(read_draco_counts(other, sizeof other).error().message, "not a Draco stream");
}

}  // namespace
}  // namespace qv
