// The OpenGL 2.1 fixed-function lighting equation (spec 2.14.1) over the compatibility
// built-ins, shared by gouraud.vert and phong.frag (inserted after their #version line).
//
// GLSL 1.20 has no built-in for enables, the light model's local viewer, two-side and colour
// control, or colour material, so the replay passes those as the glc_* uniforms below; every
// other quantity is read from gl_LightSource[], gl_FrontMaterial, gl_BackMaterial, gl_LightModel
// and the matrices, so the same replayed GL state drives fixed function and these shaders.

uniform bool glc_lighting;             // GL_LIGHTING
uniform bool glc_light_enabled[8];     // GL_LIGHT0..GL_LIGHT7
uniform bool glc_local_viewer;         // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform bool glc_two_side;             // GL_LIGHT_MODEL_TWO_SIDE
uniform bool glc_separate_specular;    // GL_LIGHT_MODEL_COLOR_CONTROL
uniform bool glc_normalize;            // GL_NORMALIZE
uniform bool glc_rescale_normal;       // GL_RESCALE_NORMAL
uniform bool glc_color_material;       // GL_COLOR_MATERIAL
uniform int glc_color_material_face;   // 0 GL_FRONT, 1 GL_BACK, 2 GL_FRONT_AND_BACK
uniform int glc_color_material_mode;   // 0 emission, 1 ambient, 2 diffuse, 3 specular,
                                       // 4 ambient_and_diffuse

struct glc_Material {
  vec4 emission;
  vec4 ambient;
  vec4 diffuse;
  vec4 specular;
  float shininess;
};

// Spec 2.11.3: n' = (normal matrix) n, then rescaled by f = 1 / |third row of M^-1| and/or
// normalized. The third row of M^-1 is the third column of its transpose, gl_NormalMatrix.
vec3 glc_eye_normal(vec3 normal) {
  vec3 n = gl_NormalMatrix * normal;
  if (glc_rescale_normal) n = n / length(gl_NormalMatrix[2]);
  if (glc_normalize) n = normalize(n);
  return n;
}

// Spec 2.14.3: with GL_COLOR_MATERIAL the current colour replaces the tracked parameter(s) of
// the tracked face(s).
glc_Material glc_material(bool back, vec4 color) {
  glc_Material m;
  if (back) {
    m = glc_Material(gl_BackMaterial.emission, gl_BackMaterial.ambient, gl_BackMaterial.diffuse,
                     gl_BackMaterial.specular, gl_BackMaterial.shininess);
  } else {
    m = glc_Material(gl_FrontMaterial.emission, gl_FrontMaterial.ambient,
                     gl_FrontMaterial.diffuse, gl_FrontMaterial.specular,
                     gl_FrontMaterial.shininess);
  }
  bool tracked = glc_color_material &&
                 (glc_color_material_face == 2 || glc_color_material_face == (back ? 1 : 0));
  if (!tracked) return m;
  if (glc_color_material_mode == 0) m.emission = color;
  if (glc_color_material_mode == 1 || glc_color_material_mode == 4) m.ambient = color;
  if (glc_color_material_mode == 2 || glc_color_material_mode == 4) m.diffuse = color;
  if (glc_color_material_mode == 3) m.specular = color;
  return m;
}

// x^s for the spec's x = max(dot, 0): 0^0 = 1 as the equation's limits give, where GLSL leaves
// pow(0, 0) undefined (and pow(x, y) for x <= 0).
float glc_power(float x, float s) {
  if (s == 0.0) return 1.0;
  return x > 0.0 ? pow(x, s) : 0.0;
}

// Spec 2.14.1 for one face: V the eye-space vertex, n its normal (negated for the back face).
// primary is c_pri with alpha d_cm's; secondary is c_sec, zero unless SEPARATE_SPECULAR_COLOR.
void glc_light(vec4 V, vec3 n, glc_Material m, out vec4 primary, out vec4 secondary) {
  vec3 v = V.xyz / V.w;
  vec3 c = m.emission.rgb + m.ambient.rgb * gl_LightModel.ambient.rgb;
  vec3 specular_sum = vec3(0.0);
  for (int i = 0; i < 8; ++i) {
    if (!glc_light_enabled[i]) continue;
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
      // For directional lights too: inside the cone when PV . s_dl >= cos(cutoff), PV = -VP;
      // the spot factor is then that dot product to the spot exponent.
      float cos_angle = dot(-VP, normalize(gl_LightSource[i].spotDirection));
      spot = cos_angle >= gl_LightSource[i].spotCosCutoff
                 ? glc_power(max(cos_angle, 0.0), gl_LightSource[i].spotExponent)
                 : 0.0;
    }
    float n_dot_VP = max(dot(n, VP), 0.0);
    vec3 VPe = glc_local_viewer ? normalize(-v) : vec3(0.0, 0.0, 1.0);
    vec3 h = normalize(VP + VPe);
    float f = n_dot_VP > 0.0 ? 1.0 : 0.0;
    float scale = attenuation * spot;
    c += scale * (m.ambient.rgb * gl_LightSource[i].ambient.rgb +
                  n_dot_VP * m.diffuse.rgb * gl_LightSource[i].diffuse.rgb);
    specular_sum += scale * f * glc_power(max(dot(n, h), 0.0), m.shininess) * m.specular.rgb *
                    gl_LightSource[i].specular.rgb;
  }
  if (glc_separate_specular) {
    primary = vec4(c, m.diffuse.a);
    secondary = vec4(specular_sum, 0.0);
  } else {
    primary = vec4(c + specular_sum, m.diffuse.a);
    secondary = vec4(0.0);
  }
  primary = clamp(primary, 0.0, 1.0);  // spec 2.14.8: colours are clamped to [0, 1]
  secondary = clamp(secondary, 0.0, 1.0);
}
