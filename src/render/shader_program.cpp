#include "render/shader_program.h"

#include <utility>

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

GLuint compile(GLenum stage, const std::string& file, std::string* error) {
  const char* source = embedded_shader(file.c_str());
  if (!source) {
    *error = "shaders/" + file + " is not embedded in this build";
    return 0;
  }
  GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    *error = "shaders/" + file + " (" + first_line(source) + ") failed to compile: " + info_log(shader, false);
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : program_(std::exchange(other.program_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (program_) glDeleteProgram(program_);
    program_ = std::exchange(other.program_, 0);
  }
  return *this;
}

bool ShaderProgram::build(const std::string& base, std::string* error,
                          const std::vector<std::string>& feedback_varyings) {
  GLuint vert = compile(GL_VERTEX_SHADER, base + ".vert", error);
  if (!vert) return false;
  GLuint frag = compile(GL_FRAGMENT_SHADER, base + ".frag", error);
  if (!frag) {
    glDeleteShader(vert);
    return false;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vert);
  glAttachShader(program, frag);
  if (!feedback_varyings.empty()) {
    std::vector<const char*> names;
    for (const auto& name : feedback_varyings) names.push_back(name.c_str());
    glTransformFeedbackVaryings(program, static_cast<GLsizei>(names.size()), names.data(),
                                GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program);
  glDeleteShader(vert);
  glDeleteShader(frag);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    *error = "shaders/" + base + ".vert + .frag failed to link: " + info_log(program, true);
    glDeleteProgram(program);
    return false;
  }
  if (program_) glDeleteProgram(program_);
  program_ = program;
  return true;
}

}  // namespace qv
