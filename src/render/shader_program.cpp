#include "render/shader_program.h"

#include <cstring>

#include <glad/gl.h>

namespace qv {
namespace {

std::string first_line(const char* source) {
  std::string text(source);
  return text.substr(0, text.find('\n'));
}

std::string info_log(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(length > 0 ? static_cast<size_t>(length) : 0, '\0');
  if (length > 0) {
    if (is_program)
      glGetProgramInfoLog(object, length, nullptr, log.data());
    else
      glGetShaderInfoLog(object, length, nullptr, log.data());
  }
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

// The compiled shader, or an error when the file is missing or does not compile. `defines` go right after
// the #version line, which must come first.
Expected<GlShader> compile(GLenum stage, const std::string& file, const std::string& defines) {
  const char* source = embedded_shader(file.c_str());
  if (!source) return fail(ErrorKind::no_display, "shaders/" + file + " is not embedded in this build");
  GlShader shader = make_gl_shader(stage);
  const char* version_end = std::strchr(source, '\n');
  const std::string text = defines.empty() || !version_end
                               ? std::string(source)
                               : std::string(source, version_end + 1) + defines + (version_end + 1);
  const char* text_ptr = text.c_str();
  glShaderSource(shader.get(), 1, &text_ptr, nullptr);
  glCompileShader(shader.get());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  if (!ok) {
    return fail(ErrorKind::no_display, "shaders/" + file + " (" + first_line(source) +
                                           ") failed to compile: " + info_log(shader.get(), false));
  }
  return shader;
}

}  // namespace

Expected<void> ShaderProgram::build(const std::string& base, const std::vector<std::string>& feedback_varyings,
                                    const std::string& defines) {
  std::vector<GlShader> stages;
  std::vector<std::pair<GLenum, std::string>> files{{GL_VERTEX_SHADER, base + ".vert"},
                                                    {GL_FRAGMENT_SHADER, base + ".frag"}};
  if (embedded_shader((base + ".geom").c_str())) files.push_back({GL_GEOMETRY_SHADER, base + ".geom"});
  for (const auto& [stage, file] : files) {
    Expected<GlShader> shader = compile(stage, file, defines);
    if (!shader) return fail(shader.error());
    stages.push_back(std::move(*shader));
  }
  GlProgram program = make_gl_program();
  for (const GlShader& stage : stages) glAttachShader(program.get(), stage.get());
  if (!feedback_varyings.empty()) {
    std::vector<const char*> names;
    for (const auto& name : feedback_varyings) names.push_back(name.c_str());
    glTransformFeedbackVaryings(program.get(), static_cast<GLsizei>(names.size()), names.data(),
                                GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program.get());
  // The shaders are flagged for deletion when `stages` dies; the program keeps what it linked.
  GLint ok = GL_FALSE;
  glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    return fail(ErrorKind::no_display, "shaders/" + base + ".vert + .frag" + (stages.size() > 2 ? " + .geom" : "") +
                                           " failed to link: " + info_log(program.get(), true));
  }
  program_ = std::move(program);
  return {};
}

int ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(program_.get(), name); }

}  // namespace qv
