#version 120
// Assignment 3: Phong shading per fragment, with the Phong specular term from the lecture:
// (R . V)^shininess, R the light direction reflected about the normal.

varying vec3 position_eye;
varying vec3 normal_eye;

void main() {
  vec3 n = normalize(normal_eye);
  vec4 light = gl_LightSource[0].position;
  vec3 L = light.w == 0.0 ? normalize(light.xyz) : normalize(light.xyz / light.w - position_eye);
  vec3 V = vec3(0.0, 0.0, 1.0);
  vec3 R = reflect(-L, n);

  float diffuse = max(dot(n, L), 0.0);
  float specular = 0.0;
  if (diffuse > 0.0) specular = pow(max(dot(R, V), 0.0), gl_FrontMaterial.shininess);

  vec3 color = gl_FrontLightModelProduct.sceneColor.rgb + gl_FrontLightProduct[0].ambient.rgb +
               diffuse * gl_FrontLightProduct[0].diffuse.rgb +
               specular * gl_FrontLightProduct[0].specular.rgb;
  gl_FragColor = vec4(clamp(color, 0.0, 1.0), gl_FrontMaterial.diffuse.a);
}
