#version 330 core
// mesh.frag: two shadings of glTF materials, both written gamma-encoded (glTF colours are linear; the
// default framebuffer is not sRGB).
// flat (u_pbr false, for teaching): base colour (factor x COLOR_0 x texture) lit by one directional
//   light plus a hemisphere ambient.
// PBR (u_pbr true): glTF's metallic-roughness BRDF (GGX, Smith, Schlick) with the normal, occlusion and
//   emissive maps, lit by a fixed studio rig of three directional lights and a procedural environment
//   (a soft sky-to-floor gradient with two softboxes, sampled along the reflection and blurred by
//   roughness, Karis' analytic split-sum term), ACES-tone-mapped. The rig and the environment are fixed
//   to the camera (u_rig_to_world), so turning the model is what changes the picture.
// Both: alpha MASK discards below the cutoff, BLEND writes alpha (the renderer blends back to front);
// lines and points without normals (zero normals) are unlit.

in vec3 v_world_position;
in vec3 v_world_normal;
in vec3 v_view_position;
in vec4 v_color;
in vec2 v_texcoord;
in vec4 v_world_tangent;  // w = +-1 with the file's TANGENT, 0 without

// Features as constants in a variant (MeshRenderer compiles one per kind of material: QV_VARIANT and the
// QV_* values defined after #version): llvmpipe runs every branch of a uniform condition under a mask,
// so a material pays for the texture paths it does not have unless they are compiled out. Without
// QV_VARIANT they are uniforms (one program for everything: the transform-feedback tests).
#ifdef QV_VARIANT
const bool u_has_texture = QV_HAS_TEXTURE;
const bool u_pbr = QV_PBR;
const bool u_has_metallic_roughness = QV_HAS_METALLIC_ROUGHNESS;
const bool u_has_normal = QV_HAS_NORMAL;
const bool u_has_occlusion = QV_HAS_OCCLUSION;
const bool u_has_emissive = QV_HAS_EMISSIVE;
#else
uniform bool u_has_texture;
uniform bool u_pbr;
uniform bool u_has_metallic_roughness;
uniform bool u_has_normal;
uniform bool u_has_occlusion;
uniform bool u_has_emissive;
#endif

uniform vec4 u_base_color_factor;  // linear RGBA
uniform sampler2D u_base_color_texture;
uniform mat3 u_base_color_transform;  // KHR_texture_transform (identity without it)
uniform vec3 u_light_dir_world;    // unit, towards the light (flat)
uniform vec3 u_eye_world;          // camera position, world units
uniform int u_alpha_mode;          // 0 OPAQUE, 1 MASK, 2 BLEND
uniform float u_alpha_cutoff;

uniform bool u_unlit;              // KHR_materials_unlit
uniform mat3 u_rig_to_world;       // the camera's frame (x right, y up, z towards the viewer) in world
uniform float u_metallic;
uniform float u_roughness;
uniform sampler2D u_metallic_roughness_texture;  // G roughness, B metallic
uniform mat3 u_metallic_roughness_transform;
uniform sampler2D u_normal_texture;
uniform mat3 u_normal_transform;
uniform float u_normal_scale;
uniform sampler2D u_occlusion_texture;  // R
uniform mat3 u_occlusion_transform;
uniform float u_occlusion_strength;
uniform vec3 u_emissive;           // linear, emissive strength included
uniform sampler2D u_emissive_texture;
uniform mat3 u_emissive_transform;

out vec4 o_color;

const float PI = 3.14159265;

vec2 uv(mat3 transform) { return (transform * vec3(v_texcoord, 1.0)).xy; }

// The alpha a material shows with, or discards the fragment (MASK).
float material_alpha(float alpha) {
  if (u_alpha_mode == 1) {
    if (alpha < u_alpha_cutoff) discard;
    return 1.0;
  }
  return u_alpha_mode == 2 ? alpha : 1.0;
}

vec3 encode(vec3 linear) { return pow(clamp(linear, 0.0, 1.0), vec3(1.0 / 2.2)); }

// --- the procedural environment, in the rig's frame (y up) ---
vec3 environment(vec3 d, float roughness) {
  float blur = 0.15 + 0.85 * roughness;
  vec3 floor_colour = vec3(0.10, 0.09, 0.085);
  vec3 horizon = vec3(0.45, 0.45, 0.47);
  vec3 sky = vec3(0.60, 0.64, 0.72);
  vec3 c = d.y >= 0.0 ? mix(horizon, sky, smoothstep(0.0, 0.6 + blur, d.y))
                      : mix(horizon, floor_colour, smoothstep(0.0, 0.15 + blur, -d.y));
  // Two softboxes: above-left in front, and right; sharp on smooth surfaces, spread on rough ones.
  float sharpness = mix(400.0, 6.0, blur);
  c += vec3(2.4) * pow(max(dot(d, normalize(vec3(-0.5, 0.7, 0.5))), 0.0), sharpness) * (1.0 - 0.7 * blur);
  c += vec3(1.2) * pow(max(dot(d, normalize(vec3(0.9, 0.2, 0.2))), 0.0), sharpness) * (1.0 - 0.7 * blur);
  return c;
}

// Irradiance over the hemisphere around n (the gradient only; the boxes add little when spread).
vec3 irradiance(vec3 n) { return environment(n, 1.0); }

float ggx(float n_h, float a) {
  float a2 = a * a;
  float d = n_h * n_h * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

float smith(float n_v, float n_l, float a) {
  float k = a * 0.5;
  return (n_v / (n_v * (1.0 - k) + k)) * (n_l / (n_l * (1.0 - k) + k));
}

// Karis, "Physically Based Shading on Mobile" (2014): the split-sum's scale and bias, fitted.
vec2 env_brdf(float n_v, float roughness) {
  vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 r = roughness * c0 + c1;
  float a004 = min(r.x * r.x, exp2(-9.28 * n_v)) * r.x + r.y;
  return vec2(-1.04, 1.04) * a004 + r.zw;
}

// Narkowicz's fit of the ACES filmic curve.
vec3 tone_map(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

vec3 shade_pbr(vec3 base, vec3 n_geometric) {
  vec3 n = n_geometric;
  if (u_has_normal) {
    // The map's texel, read once for either tangent frame (llvmpipe runs both; the implicit derivatives
    // are those of st either way).
    vec2 st = uv(u_normal_transform);
    vec3 m = texture(u_normal_texture, st).xyz * 2.0 - 1.0;
    m.xy *= u_normal_scale;
    if (abs(v_world_tangent.w) > 0.5) {
      // The file's TANGENT (glTF 2.0 3.7.2.1): B = w (N x T), the map's xyz in (T, B, N). T is made
      // orthogonal to the interpolated normal first (Gram-Schmidt), as the spec's MikkTSpace frames assume.
      vec3 t = v_world_tangent.xyz - n * dot(n, v_world_tangent.xyz);
      if (dot(t, t) > 1e-12) {
        t = normalize(t);
        vec3 b = sign(v_world_tangent.w) * cross(n, t);
        vec3 mapped = mat3(t, b, n) * m;
        if (dot(mapped, mapped) > 1e-12) n = normalize(mapped);
      }
    } else {
      // Tangent frame from screen-space derivatives, so no TANGENT is needed (Schueler, "Normal mapping
      // without precomputed tangents", 2013). glTF's v runs down the image while a map's green is up,
      // so the bitangent is the negated v gradient (b = n x t for a right-handed frame).
      vec3 dp1 = dFdx(v_world_position), dp2 = dFdy(v_world_position);
      vec2 duv1 = dFdx(st), duv2 = dFdy(st);
      vec3 dp2perp = cross(dp2, n), dp1perp = cross(n, dp1);
      vec3 t = dp2perp * duv1.x + dp1perp * duv2.x;
      vec3 b = dp2perp * duv1.y + dp1perp * duv2.y;
      float scale = inversesqrt(max(max(dot(t, t), dot(b, b)), 1e-20));
      vec3 mapped = mat3(t * scale, -b * scale, n) * m;
      if (dot(mapped, mapped) > 1e-12) n = normalize(mapped);
    }
  }
  float metallic = u_metallic, roughness = u_roughness;
  if (u_has_metallic_roughness) {
    vec4 mr = texture(u_metallic_roughness_texture, uv(u_metallic_roughness_transform));
    roughness *= mr.g;
    metallic *= mr.b;
  }
  roughness = clamp(roughness, 0.04, 1.0);
  float a = roughness * roughness;
  vec3 v = normalize(u_eye_world - v_world_position);
  float n_v = clamp(dot(n, v), 1e-4, 1.0);
  vec3 f0 = mix(vec3(0.04), base, metallic);
  vec3 diffuse_colour = base * (1.0 - metallic);

  // The studio rig: key above-left in front, fill at the right, rim behind; directions in the rig's frame.
  vec3 light_dirs[3] = vec3[3](normalize(vec3(-0.55, 0.65, 0.55)), normalize(vec3(0.8, 0.1, 0.45)),
                               normalize(vec3(0.2, 0.5, -0.85)));
  vec3 light_colours[3] = vec3[3](vec3(2.6, 2.5, 2.4), vec3(0.8, 0.85, 0.95), vec3(1.4));
  vec3 colour = vec3(0.0);
  for (int i = 0; i < 3; ++i) {
    vec3 l = u_rig_to_world * light_dirs[i];
    float n_l = dot(n, l);
    if (n_l <= 0.0) continue;
    vec3 h = normalize(l + v);
    float n_h = max(dot(n, h), 0.0);
    vec3 f = f0 + (1.0 - f0) * pow(1.0 - max(dot(v, h), 0.0), 5.0);
    vec3 specular = f * ggx(n_h, a) * smith(n_v, n_l, a) / (4.0 * n_v * n_l + 1e-4);
    colour += ((1.0 - f) * diffuse_colour / PI + specular) * light_colours[i] * n_l;
  }
  // The environment, looked up in the rig's frame.
  mat3 world_to_rig = transpose(u_rig_to_world);
  vec3 r = world_to_rig * reflect(-v, n);
  vec2 ab = env_brdf(n_v, roughness);
  vec3 ambient = diffuse_colour * irradiance(world_to_rig * n) + environment(r, roughness) * (f0 * ab.x + ab.y);
  if (u_has_occlusion) {
    float ao = texture(u_occlusion_texture, uv(u_occlusion_transform)).r;
    ambient *= 1.0 + u_occlusion_strength * (ao - 1.0);
  }
  colour += ambient;
  vec3 emissive = u_emissive;
  if (u_has_emissive) emissive *= pow(texture(u_emissive_texture, uv(u_emissive_transform)).rgb, vec3(2.2));
  colour += emissive;
  return tone_map(colour);
}

void main() {
  vec4 base = u_base_color_factor * v_color;
  if (u_has_texture) {
    vec4 texel = texture(u_base_color_texture, uv(u_base_color_transform));
    base *= vec4(pow(texel.rgb, vec3(2.2)), texel.a);  // textures are sRGB-encoded
  }
  float alpha = material_alpha(base.a);
  // One encode() at the end, not one per branch: llvmpipe runs every branch of a uniform condition under
  // a mask, so each copy would cost its three pow()s on every fragment.
  vec3 linear;
  if (dot(v_world_normal, v_world_normal) < 0.25 || (u_pbr && u_unlit)) {
    linear = base.rgb;  // lines and points without normals have zero normals: unlit, the base colour as it is
  } else {
    vec3 n = normalize(v_world_normal);
    if (!gl_FrontFacing) n = -n;  // double-sided materials: light the back face as seen
    if (u_pbr) {
      linear = shade_pbr(base.rgb, n);
    } else {
      vec3 to_eye = normalize(u_eye_world - v_world_position);
      float diffuse = max(dot(n, u_light_dir_world), 0.0);
      vec3 half_vector = normalize(u_light_dir_world + to_eye);
      float specular = diffuse > 0.0 ? pow(max(dot(n, half_vector), 0.0), 48.0) * 0.25 : 0.0;
      float hemisphere = 0.5 + 0.5 * n.y;
      vec3 ambient = mix(vec3(0.18, 0.17, 0.16), vec3(0.32, 0.34, 0.38), hemisphere);
      linear = base.rgb * (ambient + 0.85 * diffuse) + vec3(specular);
    }
  }
  o_color = vec4(encode(linear), alpha);
}
