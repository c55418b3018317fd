#version 330 core
// composite.frag: a layer of premultiplied colour laid over the framebuffer pixel for pixel (the blend
// function is ONE, ONE_MINUS_SRC_ALPHA).
uniform sampler2D u_layer;
out vec4 frag_color;
void main() { frag_color = texelFetch(u_layer, ivec2(gl_FragCoord.xy), 0); }
