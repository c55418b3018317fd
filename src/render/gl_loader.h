// gl_loader.h: loads the OpenGL 3.3 core entry points through glad from the host's proc-address function
// (glfwGetProcAddress in the window, OSMesaGetProcAddress headless). Every GL call in quatview goes through
// these pointers: linking libGL and libOSMesa and calling GL directly renders nothing in one of them.
#pragma once

#include <string>

#include <glad/gl.h>

namespace qv {

// Call with the context current. Returns false with a sentence when the context is older than 3.3.
bool load_gl_functions(GLADloadfunc get_proc_address, std::string* error);

// "llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Core Profile) Mesa 22.3.6": stored beside goldens.
std::string gl_renderer_string();

}  // namespace qv
