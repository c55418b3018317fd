// gl_object.h: GL names as move-only values. A GlObject owns one name and deletes it when it dies, so
// holders need no release() and no shutdown order beyond one rule: GL objects die before their context
// (hosts declare the context first; members are destroyed in reverse). The header needs no GL types:
// names are GLuint, which is unsigned int (checked in gl_object.cpp).
#pragma once

#include <utility>

namespace qv {

// Which glDelete* frees a name.
enum class GlKind { buffer, vertex_array, texture, shader, program, framebuffer, renderbuffer };

// glDelete* for one name of `kind`; 0 is ignored, as GL does.
void delete_gl_name(GlKind kind, unsigned name);

template <GlKind kind>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(unsigned name) : name_(name) {}
  ~GlObject() { reset(); }
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0u)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0u);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  unsigned get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  // Deletes the name now (the context must be current).
  void reset() {
    delete_gl_name(kind, name_);
    name_ = 0;
  }

 private:
  unsigned name_ = 0;
};

using GlBuffer = GlObject<GlKind::buffer>;
using GlVertexArray = GlObject<GlKind::vertex_array>;
using GlTexture = GlObject<GlKind::texture>;
using GlShader = GlObject<GlKind::shader>;
using GlProgram = GlObject<GlKind::program>;
using GlFramebuffer = GlObject<GlKind::framebuffer>;
using GlRenderbuffer = GlObject<GlKind::renderbuffer>;

// New names (glGen*/glCreate*); the context must be current. shader_stage: GL_VERTEX_SHADER, ...
GlBuffer make_gl_buffer();
GlVertexArray make_gl_vertex_array();
GlTexture make_gl_texture();
GlShader make_gl_shader(unsigned shader_stage);
GlProgram make_gl_program();
GlFramebuffer make_gl_framebuffer();
GlRenderbuffer make_gl_renderbuffer();

}  // namespace qv
