// shader_program.h: a linked GL program built from the shaders embedded from shaders/ (paired by name:
// mesh.vert + mesh.frag). Errors name the file, its #version line and the driver's info log.
#pragma once

#include <string>
#include <vector>

#include <glad/gl.h>

namespace qv {

// The text of shaders/<name> as embedded at build time, or nullptr.
const char* embedded_shader(const char* name);

class ShaderProgram {
 public:
  ShaderProgram() = default;
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // Compiles and links `base`.vert + `base`.frag. `feedback_varyings`, when given, are captured by
  // transform feedback (interleaved), which is how tests read the vertex shader's output back.
  bool build(const std::string& base, std::string* error,
             const std::vector<std::string>& feedback_varyings = {});

  GLuint id() const { return program_; }
  // Looked up once after linking; -1 for a uniform the driver optimised away.
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

 private:
  GLuint program_ = 0;
};

}  // namespace qv
