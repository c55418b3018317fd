#include "render/gpu_mesh.h"

#include <cstdint>
#include <limits>

#include <glm/common.hpp>

#include <glad/gl.h>

#include "render/gl_errors.h"

namespace qv {
namespace {

GlBuffer make_buffer(GLenum target, const void* data, std::size_t bytes) {
  GlBuffer buffer = make_gl_buffer();
  glBindBuffer(target, buffer.get());
  glBufferData(target, static_cast<GLsizeiptr>(bytes), data, GL_STATIC_DRAW);
  return buffer;
}

bool uses_mipmaps(int min_filter) {
  return min_filter == GL_NEAREST_MIPMAP_NEAREST || min_filter == GL_LINEAR_MIPMAP_NEAREST ||
         min_filter == GL_NEAREST_MIPMAP_LINEAR || min_filter == GL_LINEAR_MIPMAP_LINEAR;
}

GLint valid_wrap(int wrap) { return (wrap == GL_CLAMP_TO_EDGE || wrap == GL_MIRRORED_REPEAT) ? wrap : GL_REPEAT; }

GlTexture make_texture(const TextureImage& image) {
  GlTexture texture = make_gl_texture();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, valid_wrap(image.wrap_s));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, valid_wrap(image.wrap_t));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, image.mag_filter == GL_NEAREST ? GL_NEAREST : GL_LINEAR);
  int min_filter = image.min_filter;
  if (!uses_mipmaps(min_filter) && min_filter != GL_NEAREST && min_filter != GL_LINEAR)
    min_filter = GL_LINEAR_MIPMAP_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
  if (uses_mipmaps(min_filter)) glGenerateMipmap(GL_TEXTURE_2D);
  return texture;
}

}  // namespace

void GpuMesh::upload(const MeshData& mesh) {
  *this = GpuMesh();
  vertex_count_ = mesh.positions.size();
  triangle_count_ = mesh.indices.size() / 3;
  bounds_ = mesh.bounds;
  if (vertex_count_ == 0 || (mesh.indices.empty() && mesh.line_indices.empty() && mesh.point_indices.empty())) return;

  vao_ = make_gl_vertex_array();
  glBindVertexArray(vao_.get());

  auto attribute = [&](GLuint location, const void* data, std::size_t bytes, GLint components) {
    buffers_.push_back(make_buffer(GL_ARRAY_BUFFER, data, bytes));
    attributes_.push_back({location, buffers_.back().get(), components});
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, 0, nullptr);
  };
  attribute(0, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3), 3);
  attribute(1, mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3), 3);
  if (mesh.colors.size() == vertex_count_) {
    attribute(2, mesh.colors.data(), mesh.colors.size() * sizeof(glm::vec4), 4);
  } else {
    glDisableVertexAttribArray(2);
    glVertexAttrib4f(2, 1.0f, 1.0f, 1.0f, 1.0f);
  }
  if (mesh.texcoords.size() == vertex_count_) {
    attribute(3, mesh.texcoords.data(), mesh.texcoords.size() * sizeof(glm::vec2), 2);
  } else {
    glDisableVertexAttribArray(3);
    glVertexAttrib2f(3, 0.0f, 0.0f);
  }
  if (mesh.tangents.size() == vertex_count_) {
    attribute(4, mesh.tangents.data(), mesh.tangents.size() * sizeof(glm::vec4), 4);
  } else {
    glDisableVertexAttribArray(4);
    glVertexAttrib4f(4, 0.0f, 0.0f, 0.0f, 0.0f);  // w = 0: no tangent, the derivative frame is used
  }

  // One index buffer: triangles, then segments, then points. 16-bit indices halve index bandwidth; most
  // models fit.
  std::vector<std::uint32_t> joined;
  const std::vector<std::uint32_t>* all = &mesh.indices;
  if (!mesh.line_indices.empty() || !mesh.point_indices.empty()) {
    joined.reserve(mesh.indices.size() + mesh.line_indices.size() + mesh.point_indices.size());
    joined = mesh.indices;
    joined.insert(joined.end(), mesh.line_indices.begin(), mesh.line_indices.end());
    joined.insert(joined.end(), mesh.point_indices.begin(), mesh.point_indices.end());
    all = &joined;
  }
  std::size_t index_size = sizeof(std::uint32_t);
  if (vertex_count_ <= std::numeric_limits<std::uint16_t>::max()) {
    std::vector<std::uint16_t> short_indices(all->begin(), all->end());
    buffers_.push_back(
        make_buffer(GL_ELEMENT_ARRAY_BUFFER, short_indices.data(), short_indices.size() * sizeof(std::uint16_t)));
    index_type_ = GL_UNSIGNED_SHORT;
    index_size = sizeof(std::uint16_t);
  } else {
    buffers_.push_back(make_buffer(GL_ELEMENT_ARRAY_BUFFER, all->data(), all->size() * sizeof(std::uint32_t)));
    index_type_ = GL_UNSIGNED_INT;
  }
  glBindVertexArray(0);

  for (const TextureImage& image : mesh.textures)
    textures_.push_back(image.width > 0 && image.height > 0 ? make_texture(image) : GlTexture());

  auto texture_name = [&](int texture) -> unsigned {
    return texture >= 0 && texture < static_cast<int>(textures_.size()) ? textures_[std::size_t(texture)].get() : 0;
  };
  auto centre_of = [&](std::uint32_t first, std::uint32_t count) {
    glm::vec3 low(std::numeric_limits<float>::max()), high(-std::numeric_limits<float>::max());
    for (std::uint32_t i = first; i < first + count; ++i) {
      const glm::vec3& p = mesh.positions[(*all)[i]];
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    return count ? 0.5f * (low + high) : glm::vec3(0.0f);
  };
  auto add_submesh = [&](std::uint32_t first, std::uint32_t count, int material, GLenum mode = GL_TRIANGLES) {
    GpuSubmesh sub;
    sub.mode = mode;
    sub.index_count = static_cast<int>(count);
    sub.index_byte_offset = first * index_size;
    if (material >= 0 && material < static_cast<int>(mesh.materials.size())) {
      const Material& m = mesh.materials[static_cast<std::size_t>(material)];
      sub.base_color_factor = m.base_color_factor;
      sub.double_sided = m.double_sided;
      sub.base_color_transform = m.base_color_transform;
      sub.texture = texture_name(m.base_color_texture);
      sub.metallic = m.metallic_factor;
      sub.roughness = m.roughness_factor;
      sub.metallic_roughness_texture = texture_name(m.metallic_roughness.texture);
      sub.metallic_roughness_transform = m.metallic_roughness.transform;
      sub.normal_texture = texture_name(m.normal.texture);
      sub.normal_transform = m.normal.transform;
      sub.normal_scale = m.normal_scale;
      sub.occlusion_texture = texture_name(m.occlusion.texture);
      sub.occlusion_transform = m.occlusion.transform;
      sub.occlusion_strength = m.occlusion_strength;
      sub.emissive = m.emissive_factor;
      sub.emissive_texture = texture_name(m.emissive.texture);
      sub.emissive_transform = m.emissive.transform;
      sub.alpha_mode = m.alpha_mode;
      sub.alpha_cutoff = m.alpha_cutoff;
      sub.unlit = m.unlit;
    }
    if (sub.alpha_mode == AlphaMode::blend) sub.centre = centre_of(first, count);
    if (mode == GL_TRIANGLES) triangle_materials_.push_back(sub);
    if (mode != GL_TRIANGLES && sub.index_count > 0) tail_submeshes_.push_back(sub);
    if (sub.index_count > 0) submeshes_.push_back(sub);
  };
  if (mesh.submeshes.empty()) {
    add_submesh(0, static_cast<std::uint32_t>(mesh.indices.size()), -1);
  } else {
    for (const Submesh& s : mesh.submeshes) add_submesh(s.first_index, s.index_count, s.material);
  }
  const auto lines_start = static_cast<std::uint32_t>(mesh.indices.size());
  const auto points_start = static_cast<std::uint32_t>(lines_start + mesh.line_indices.size());
  for (const Submesh& s : mesh.line_submeshes)
    add_submesh(lines_start + s.first_index, s.index_count, s.material, GL_LINES);
  for (const Submesh& s : mesh.point_submeshes) {
    add_submesh(points_start + s.first_index, s.index_count, s.material, GL_POINTS);
    has_points_ = true;
  }
  tail_index_offset_ = lines_start * index_size;
  tail_index_count_ = mesh.line_indices.size() + mesh.point_indices.size();
  check_gl_errors("after GpuMesh::upload");
}

void GpuMesh::bind_attributes() const {
  for (const Attribute& a : attributes_) {
    glBindBuffer(GL_ARRAY_BUFFER, a.buffer);
    glEnableVertexAttribArray(a.location);
    glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, 0, nullptr);
  }
}

void GpuMesh::add_level(const std::vector<std::uint32_t>& indices, const std::vector<Submesh>& submeshes,
                        float error_of_radius) {
  // A mesh without submeshes has one; so may its level.
  const std::vector<Submesh> whole = {{0, static_cast<std::uint32_t>(indices.size()), -1}};
  const std::vector<Submesh>& runs = submeshes.empty() && triangle_materials_.size() == 1 ? whole : submeshes;
  if (!vao_ || runs.size() != triangle_materials_.size()) return;  // not made from this mesh
  for (std::uint32_t i : indices)
    if (i >= vertex_count_) return;
  const std::size_t index_size = index_type_ == GL_UNSIGNED_SHORT ? sizeof(std::uint16_t) : sizeof(std::uint32_t);
  const std::size_t triangle_bytes = indices.size() * index_size, tail_bytes = tail_index_count_ * index_size;
  Level level;
  level.vao = make_gl_vertex_array();
  glBindVertexArray(level.vao.get());
  bind_attributes();
  level.indices = make_gl_buffer();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, level.indices.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangle_bytes + tail_bytes), nullptr, GL_STATIC_DRAW);
  if (index_type_ == GL_UNSIGNED_SHORT) {
    const std::vector<std::uint16_t> short_indices(indices.begin(), indices.end());
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(triangle_bytes), short_indices.data());
  } else {
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(triangle_bytes), indices.data());
  }
  if (tail_bytes > 0) {
    // The lines and points, copied from the full mesh's index buffer (the vertex array holds its binding).
    GLint full = 0;
    glBindVertexArray(vao_.get());
    glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &full);
    glBindVertexArray(0);
    glBindBuffer(GL_COPY_READ_BUFFER, static_cast<GLuint>(full));
    glBindBuffer(GL_COPY_WRITE_BUFFER, level.indices.get());
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, static_cast<GLintptr>(tail_index_offset_),
                        static_cast<GLintptr>(triangle_bytes), static_cast<GLsizeiptr>(tail_bytes));
  }
  glBindVertexArray(0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    GpuSubmesh sub = triangle_materials_[i];
    sub.index_count = static_cast<int>(runs[i].index_count);
    sub.index_byte_offset = runs[i].first_index * index_size;
    if (sub.index_count > 0) level.submeshes.push_back(sub);
  }
  for (GpuSubmesh sub : tail_submeshes_) {
    sub.index_byte_offset = sub.index_byte_offset - tail_index_offset_ + triangle_bytes;
    level.submeshes.push_back(sub);
  }
  level.triangles = indices.size() / 3;
  level_errors_.push_back(error_of_radius * bounds_.radius);
  levels_.push_back(std::move(level));
  check_gl_errors("after GpuMesh::add_level");
}

}  // namespace qv
