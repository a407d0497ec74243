#version 120
// Per-fragment lighting with the fixed-function equation of spec 2.14.1, read the way course
// code and the classic Blinn-Phong tutorials (Lighthouse3D, the Orange Book) read it: through
// GLSL 1.20's built-in uniforms (GLSL 1.20 7.5, GL 2.1 2.15.3), including the ones the GL
// derives from the state:
//   gl_FrontLightModelProduct.sceneColor  e_cm + a_cm a_cs
//   gl_FrontLightProduct[i].ambient       a_cm a_cli
//   gl_FrontLightProduct[i].diffuse       d_cm d_cli
//   gl_FrontLightProduct[i].specular      s_cm s_cli
//   gl_LightSource[i].halfVector          h_i of a directional light and the infinite viewer
//   gl_LightSource[i].spotCosCutoff       cos(c_rli)
// with gl_BackLightModelProduct and gl_BackLightProduct for the back face of the two-sided
// light model. Standalone: ff_lighting.glsl is not inserted. GLSL 1.20 has no built-in for the
// enables, the light model's local viewer, two-side and colour control, or colour material, so
// those are the glc_* uniforms below, declared with the names and types of ff_lighting.glsl so
// the harness sets them (glsl_uniforms.cpp).

uniform bool glc_lighting;             // GL_LIGHTING
uniform bool glc_light_enabled[8];     // GL_LIGHT0..GL_LIGHT7
uniform bool glc_local_viewer;         // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform bool glc_two_side;             // GL_LIGHT_MODEL_TWO_SIDE
uniform bool glc_separate_specular;    // GL_LIGHT_MODEL_COLOR_CONTROL
uniform bool glc_color_material;       // GL_COLOR_MATERIAL
uniform int glc_color_material_face;   // 0 GL_FRONT, 1 GL_BACK, 2 GL_FRONT_AND_BACK
uniform int glc_color_material_mode;   // 0 emission, 1 ambient, 2 diffuse, 3 specular,
                                       // 4 ambient_and_diffuse

varying vec4 glc_eye_position;
varying vec3 glc_eye_normal_v;

// x^s for the spec's x = max(dot, 0): 0^0 = 1 as the equation's limits give, where GLSL leaves
// pow(0, 0) undefined (and pow(x, y) for x <= 0).
float glc_power(float x, float s) {
  if (s == 0.0) return 1.0;
  return x > 0.0 ? pow(x, s) : 0.0;
}

// Spec 2.14.3: the material parameters of this face that GL_COLOR_MATERIAL replaces by the
// current colour.
struct glc_Tracked {
  bool emission;
  bool ambient;
  bool diffuse;
  bool specular;
};

glc_Tracked glc_tracked(bool back) {
  bool face = glc_color_material &&
              (glc_color_material_face == 2 || glc_color_material_face == (back ? 1 : 0));
  int mode = glc_color_material_mode;
  return glc_Tracked(face && mode == 0, face && (mode == 1 || mode == 4),
                     face && (mode == 2 || mode == 4), face && mode == 3);
}

void main() {
  if (!glc_lighting) {
    gl_FragColor = gl_Color;
    return;
  }
  // The back face (two-sided light model) is told by gl_FrontFacing and lit with -n (spec
  // 2.14.1); the interpolated normal is renormalized.
  bool back = glc_two_side && !gl_FrontFacing;
  vec3 n = normalize(glc_eye_normal_v);
  if (back) n = -n;
  vec3 v = glc_eye_position.xyz / glc_eye_position.w;

  // Under GL_COLOR_MATERIAL the derived products cannot follow each vertex's colour: the GL
  // computes them once per draw from the material state (they are uniforms, GLSL 1.20 7.5),
  // while spec 2.14.3 replaces the tracked material parameters by the colour of each vertex. So
  // for the tracked components this shader uses gl_Color (the vertex colour, carried in
  // gl_FrontColor/gl_BackColor by phong_builtins.vert and interpolated) times the light's raw
  // colour, or the light model's ambient, and the products only for the untracked ones.
  glc_Tracked tracked = glc_tracked(back);
  vec4 color = gl_Color;

  // Spec 2.14.1: e_cm + a_cm a_cs, then the sum over the enabled lights.
  vec3 c;
  if (tracked.emission || tracked.ambient) {
    vec3 e_cm = tracked.emission ? color.rgb
                                 : (back ? gl_BackMaterial.emission.rgb
                                         : gl_FrontMaterial.emission.rgb);
    vec3 a_cm = tracked.ambient ? color.rgb
                                : (back ? gl_BackMaterial.ambient.rgb
                                        : gl_FrontMaterial.ambient.rgb);
    c = e_cm + a_cm * gl_LightModel.ambient.rgb;
  } else {
    c = back ? gl_BackLightModelProduct.sceneColor.rgb : gl_FrontLightModelProduct.sceneColor.rgb;
  }
  float s_rm = back ? gl_BackMaterial.shininess : gl_FrontMaterial.shininess;
  vec3 specular_sum = vec3(0.0);
  for (int i = 0; i < 8; ++i) {
    if (!glc_light_enabled[i]) continue;
    vec3 ambient_product = back ? gl_BackLightProduct[i].ambient.rgb
                                : gl_FrontLightProduct[i].ambient.rgb;
    vec3 diffuse_product = back ? gl_BackLightProduct[i].diffuse.rgb
                                : gl_FrontLightProduct[i].diffuse.rgb;
    vec3 specular_product = back ? gl_BackLightProduct[i].specular.rgb
                                 : gl_FrontLightProduct[i].specular.rgb;
    if (tracked.ambient) ambient_product = color.rgb * gl_LightSource[i].ambient.rgb;
    if (tracked.diffuse) diffuse_product = color.rgb * gl_LightSource[i].diffuse.rgb;
    if (tracked.specular) specular_product = color.rgb * gl_LightSource[i].specular.rgb;

    vec4 P = gl_LightSource[i].position;
    vec3 VP;
    float attenuation = 1.0;
    float spot = 1.0;
    if (P.w != 0.0) {
      // Positional: VP from the vertex to the light, attenuation 1/(k0 + k1 d + k2 d^2).
      vec3 to_light = P.xyz / P.w - v;
      float d = length(to_light);
      VP = to_light / d;
      attenuation = 1.0 / (gl_LightSource[i].constantAttenuation +
                           gl_LightSource[i].linearAttenuation * d +
                           gl_LightSource[i].quadraticAttenuation * d * d);
    } else {
      VP = normalize(P.xyz);  // directional: attenuation is 1
    }
    if (gl_LightSource[i].spotCutoff != 180.0) {
      // For directional lights too: inside the cone when PV . s_dl >= cos(c_rl), PV = -VP; the
      // spot factor is then that dot product to the spot exponent.
      float cos_angle = dot(-VP, normalize(gl_LightSource[i].spotDirection));
      spot = cos_angle >= gl_LightSource[i].spotCosCutoff
                 ? glc_power(max(cos_angle, 0.0), gl_LightSource[i].spotExponent)
                 : 0.0;
    }
    // Spec 2.14.1: h_i = VP_pli + VP_e, with VP_e = (0, 0, 1) for the infinite viewer. Only for a
    // directional light and the infinite viewer is h_i the same at every vertex, which is what
    // the halfVector uniform holds; otherwise it is computed here from the eye position.
    vec3 h;
    if (P.w == 0.0 && !glc_local_viewer) {
      h = normalize(gl_LightSource[i].halfVector.xyz);
    } else {
      vec3 VPe = glc_local_viewer ? normalize(-v) : vec3(0.0, 0.0, 1.0);
      h = normalize(VP + VPe);
    }
    float n_dot_VP = max(dot(n, VP), 0.0);
    float f = n_dot_VP > 0.0 ? 1.0 : 0.0;
    float scale = attenuation * spot;
    c += scale * (ambient_product + n_dot_VP * diffuse_product);
    specular_sum += scale * f * glc_power(max(dot(n, h), 0.0), s_rm) * specular_product;
  }

  // Spec 2.14.1: the alpha of c_pri is that of d_cm (sceneColor's alpha is not defined by GLSL
  // 1.20 7.5, so the material's is read).
  float alpha = tracked.diffuse ? color.a : (back ? gl_BackMaterial.diffuse.a
                                                  : gl_FrontMaterial.diffuse.a);
  vec4 primary;
  vec4 secondary;
  if (glc_separate_specular) {
    primary = vec4(c, alpha);
    secondary = vec4(specular_sum, 0.0);
  } else {
    primary = vec4(c + specular_sum, alpha);
    secondary = vec4(0.0);
  }
  primary = clamp(primary, 0.0, 1.0);  // spec 2.14.8: colours are clamped to [0, 1]
  secondary = clamp(secondary, 0.0, 1.0);
  gl_FragColor = clamp(primary + vec4(secondary.rgb, 0.0), 0.0, 1.0);  // colour sum, spec 3.9
}
