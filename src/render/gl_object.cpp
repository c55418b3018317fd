#include "render/gl_object.h"

#include <type_traits>

#include <glad/gl.h>

namespace qv {

static_assert(std::is_same_v<GLuint, unsigned>, "gl_object.h stores GLuint names as unsigned");
static_assert(std::is_same_v<GLenum, unsigned>, "make_gl_shader takes the GLenum stage as unsigned");

void delete_gl_name(GlKind kind, unsigned name) {
  if (name == 0) return;
  switch (kind) {
    case GlKind::buffer: glDeleteBuffers(1, &name); break;
    case GlKind::vertex_array: glDeleteVertexArrays(1, &name); break;
    case GlKind::texture: glDeleteTextures(1, &name); break;
    case GlKind::shader: glDeleteShader(name); break;
    case GlKind::program: glDeleteProgram(name); break;
    case GlKind::framebuffer: glDeleteFramebuffers(1, &name); break;
    case GlKind::renderbuffer: glDeleteRenderbuffers(1, &name); break;
  }
}

GlBuffer make_gl_buffer() {
  GLuint name = 0;
  glGenBuffers(1, &name);
  return GlBuffer(name);
}

GlVertexArray make_gl_vertex_array() {
  GLuint name = 0;
  glGenVertexArrays(1, &name);
  return GlVertexArray(name);
}

GlTexture make_gl_texture() {
  GLuint name = 0;
  glGenTextures(1, &name);
  return GlTexture(name);
}

GlShader make_gl_shader(unsigned shader_stage) { return GlShader(glCreateShader(shader_stage)); }

GlProgram make_gl_program() { return GlProgram(glCreateProgram()); }

GlFramebuffer make_gl_framebuffer() {
  GLuint name = 0;
  glGenFramebuffers(1, &name);
  return GlFramebuffer(name);
}

GlRenderbuffer make_gl_renderbuffer() {
  GLuint name = 0;
  glGenRenderbuffers(1, &name);
  return GlRenderbuffer(name);
}

}  // namespace qv
