#version 120
// Mistake (first_light_only): only light 0 is lit; lights 1 to 7 are never looked at.
// Assignment 4: per-fragment lighting with OpenGL 2.1's whole lighting equation (spec 2.14.1):
//
//   color = emission + global ambient * ambient
//         + sum over the enabled lights i of
//             attenuation_i * spot_i * (ambient_i + diffuse (n . L) + specular (n . H)^shininess)
//
// for all 8 lights, positional or directional, with attenuation, spotlights, a local or
// infinite viewer, and two-sided lighting (the back faces get the back material and -n).

// What GLSL 1.20 has no built-in for: the harness sets these before every draw.
uniform bool glc_lighting;           // GL_LIGHTING
uniform bool glc_light_enabled[8];   // GL_LIGHT0 .. GL_LIGHT7
uniform bool glc_two_side;           // GL_LIGHT_MODEL_TWO_SIDE
uniform bool glc_local_viewer;       // GL_LIGHT_MODEL_LOCAL_VIEWER
uniform bool glc_separate_specular;  // GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR

varying vec4 position_eye;
varying vec3 normal_eye;

// x^s, with 0^0 = 1 as the equation means it (GLSL leaves pow(0, 0) undefined).
float power(float x, float s) {
  if (s == 0.0) return 1.0;
  return x > 0.0 ? pow(x, s) : 0.0;
}

void main() {
  // Without GL_LIGHTING the colour is the vertex colour, unlit.
  if (!glc_lighting) {
    gl_FragColor = gl_Color;
    return;
  }

  // Two-sided lighting: a back face is lit with the back material and the flipped normal.
  bool back = glc_two_side && !gl_FrontFacing;
  vec3 n = normalize(normal_eye);  // interpolation shortens the normal
  if (back) n = -n;

  vec4 emission = back ? gl_BackMaterial.emission : gl_FrontMaterial.emission;
  vec4 ambient = back ? gl_BackMaterial.ambient : gl_FrontMaterial.ambient;
  vec4 diffuse = back ? gl_BackMaterial.diffuse : gl_FrontMaterial.diffuse;
  vec4 specular = back ? gl_BackMaterial.specular : gl_FrontMaterial.specular;
  float shininess = back ? gl_BackMaterial.shininess : gl_FrontMaterial.shininess;

  vec3 p = position_eye.xyz / position_eye.w;
  // The direction to the viewer: +z for a viewer at infinity (OpenGL's default), else from the
  // point to the eye at the origin.
  vec3 V = glc_local_viewer ? normalize(-p) : vec3(0.0, 0.0, 1.0);

  // Emission and the global ambient light.
  vec3 color = emission.rgb + ambient.rgb * gl_LightModel.ambient.rgb;
  vec3 highlights = vec3(0.0);

  for (int i = 0; i < 1; ++i) {
    if (!glc_light_enabled[i]) continue;  // a disabled light adds nothing

    // The direction L to the light, and its distance attenuation.
    vec4 light = gl_LightSource[i].position;
    vec3 L;
    float attenuation = 1.0;
    if (light.w != 0.0) {
      // Positional light: 1 / (constant + linear d + quadratic d^2).
      vec3 to_light = light.xyz / light.w - p;
      float d = length(to_light);
      L = to_light / d;
      attenuation = 1.0 / (gl_LightSource[i].constantAttenuation +
                           gl_LightSource[i].linearAttenuation * d +
                           gl_LightSource[i].quadraticAttenuation * d * d);
    } else {
      L = normalize(light.xyz);  // directional light: no attenuation
    }

    // The spotlight cone. A cutoff of 180 means no spotlight at all (and Mesa's spotCosCutoff
    // reads 0 then, not -1, so test the cutoff itself first).
    float spot = 1.0;
    if (gl_LightSource[i].spotCutoff != 180.0) {
      float cos_angle = dot(-L, normalize(gl_LightSource[i].spotDirection));
      if (cos_angle >= gl_LightSource[i].spotCosCutoff)
        spot = power(max(cos_angle, 0.0), gl_LightSource[i].spotExponent);
      else
        spot = 0.0;  // outside the cone
    }

    // Diffuse n . L, and the specular (n . H)^shininess with the half vector H of L and V
    // (computed here: Mesa's halfVector uniform is zero for a light at its default position).
    // No highlight where the light does not reach the surface (n . L <= 0).
    float n_dot_l = max(dot(n, L), 0.0);
    vec3 H = normalize(L + V);
    float shine = n_dot_l > 0.0 ? power(max(dot(n, H), 0.0), shininess) : 0.0;

    float scale = attenuation * spot;
    color += scale * (ambient.rgb * gl_LightSource[i].ambient.rgb +
                      n_dot_l * diffuse.rgb * gl_LightSource[i].diffuse.rgb);
    highlights += scale * shine * specular.rgb * gl_LightSource[i].specular.rgb;
  }

  // Each colour is clamped to [0, 1]; with GL_SEPARATE_SPECULAR_COLOR the highlights are a
  // second colour added after clamping the first.
  vec3 result;
  if (glc_separate_specular)
    result = clamp(color, 0.0, 1.0) + clamp(highlights, 0.0, 1.0);
  else
    result = color + highlights;
  gl_FragColor = vec4(clamp(result, 0.0, 1.0), diffuse.a);
}
