// back_buffer_age.h: how many frames old the window's back buffer is when the next frame starts
// (GLX_EXT_buffer_age): 1 = it still holds the last frame, so a frame may redraw only what changed;
// 0 = unknown or undefined contents, so everything must be drawn. Mesa's software rasteriser under X
// reports 1.
#pragma once

struct GLFWwindow;

namespace qv {

// Needs the window's context current. 0 off X11 or without the extension.
int back_buffer_age(GLFWwindow* window);

}  // namespace qv
