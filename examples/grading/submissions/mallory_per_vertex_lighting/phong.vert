#version 120
// Mistake: per_vertex_lighting (docs/mistakes.md): the lighting of
// alice_correct's fragment shader is computed here, per vertex, and the colour interpolated
// (Gouraud) instead of lighting each fragment.

varying vec4 color;

void main() {
  vec3 position_eye = vec3(gl_ModelViewMatrix * gl_Vertex);
  vec3 n = normalize(gl_NormalMatrix * gl_Normal);
  vec4 light = gl_LightSource[0].position;
  vec3 L = light.w == 0.0 ? normalize(light.xyz) : normalize(light.xyz / light.w - position_eye);
  vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));

  float diffuse = max(dot(n, L), 0.0);
  float specular = 0.0;
  if (diffuse > 0.0) specular = pow(max(dot(n, H), 0.0), gl_FrontMaterial.shininess);

  vec3 lit = gl_FrontLightModelProduct.sceneColor.rgb + gl_FrontLightProduct[0].ambient.rgb +
             diffuse * gl_FrontLightProduct[0].diffuse.rgb +
             specular * gl_FrontLightProduct[0].specular.rgb;
  color = vec4(clamp(lit, 0.0, 1.0), gl_FrontMaterial.diffuse.a);
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
