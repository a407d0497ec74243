#version 120
// Assignment 3: Phong shading, with a softer highlight: the highlight is averaged over
// samples x samples normals tilted towards it.

varying vec3 position_eye;
varying vec3 normal_eye;

uniform int samples;  // never set by the program, so 0

void main() {
  vec3 n = normalize(normal_eye);
  vec4 light = gl_LightSource[0].position;
  vec3 L = light.w == 0.0 ? normalize(light.xyz) : normalize(light.xyz / light.w - position_eye);
  vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));
  float diffuse = max(dot(n, L), 0.0);

  float specular = 0.0;
  for (int i = 1; i != samples; ++i) {    // 1 .. samples - 1; with samples 0, i never meets it
    for (int j = 1; j != samples; ++j) {
      vec3 m = n;
      for (int k = 0; k < 32; ++k)  // tilt the normal towards H in small, wobbling steps
        m = normalize(m + 0.001 * float(i - j) * sin(float(k) + m.x) * H);
      specular += pow(max(dot(m, H), 0.0), gl_FrontMaterial.shininess) / float(samples * samples);
    }
  }

  vec3 color = gl_FrontLightModelProduct.sceneColor.rgb + gl_FrontLightProduct[0].ambient.rgb +
               diffuse * gl_FrontLightProduct[0].diffuse.rgb +
               specular * gl_FrontLightProduct[0].specular.rgb;
  gl_FragColor = vec4(clamp(color, 0.0, 1.0), gl_FrontMaterial.diffuse.a);
}
