// shader_program.h: a linked GL program built from the shaders embedded from shaders/ (paired by name:
// mesh.vert + mesh.frag, and overlay.geom where one exists). Errors name the file, its #version line and
// the driver's info log. Move-only: it owns the program (gl_object.h).
#pragma once

#include <string>
#include <vector>

#include "error/error.h"
#include "render/gl_object.h"

namespace qv {

// The text of shaders/<name> as embedded at build time, or nullptr.
const char* embedded_shader(const char* name);

class ShaderProgram {
 public:
  // Compiles and links `base`.vert + `base`.frag (+ `base`.geom when embedded); on success replaces the
  // program held. `feedback_varyings`, when given, are captured by transform feedback (interleaved), which
  // is how tests read the vertex shader's output back. `defines` ("#define X 1\n" lines) go after each
  // stage's #version line: variants of one source.
  Expected<void> build(const std::string& base, const std::vector<std::string>& feedback_varyings = {},
                       const std::string& defines = "");

  unsigned id() const { return program_.get(); }
  // Looked up once after linking; -1 for a uniform the driver optimised away.
  int uniform(const char* name) const;

 private:
  GlProgram program_;
};

}  // namespace qv
