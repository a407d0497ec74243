#version 120
// Mistake: object_space_light (docs/mistakes.md): the light position, already in eye coordinates,
// is transformed by the modelview again as if it were in object coordinates.
// Assignment 3: per-fragment Phong shading with OpenGL's lighting equation for light 0:
// global ambient + light ambient + diffuse (n . L) + specular (n . H)^shininess, where H is the
// half vector between the light and a viewer at infinity along +z (OpenGL's default).

varying vec3 position_eye;
varying vec3 normal_eye;

void main() {
  vec3 n = normalize(normal_eye);  // interpolation shortens the normal
  vec4 light = gl_ModelViewMatrix * gl_LightSource[0].position;
  vec3 L = light.w == 0.0 ? normalize(light.xyz) : normalize(light.xyz / light.w - position_eye);
  vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));

  float diffuse = max(dot(n, L), 0.0);
  float specular = 0.0;
  if (diffuse > 0.0) specular = pow(max(dot(n, H), 0.0), gl_FrontMaterial.shininess);

  vec3 color = gl_FrontLightModelProduct.sceneColor.rgb + gl_FrontLightProduct[0].ambient.rgb +
               diffuse * gl_FrontLightProduct[0].diffuse.rgb +
               specular * gl_FrontLightProduct[0].specular.rgb;
  gl_FragColor = vec4(clamp(color, 0.0, 1.0), gl_FrontMaterial.diffuse.a);
}
