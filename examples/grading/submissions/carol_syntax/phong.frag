#version 120
// Assignment 3: Phong shading.

varying vec3 position_eye;
varying vec3 normal_eye;

void main() {
  vec3 n = normalize(normal_eye);
  vec3 L = normalize(gl_LightSource[0].position - position_eye);
  vec3 H = normalize(L + vec3(0.0, 0.0, 1.0));
  float diffuse = max(dot(n, L), 0.0);
  float specular = pow(max(dot(n, H), 0.0), gl_FrontMaterial.shininess);
  gl_FragColor = gl_FrontLightModelProduct.sceneColor + diffuse * gl_FrontLightProduct[0].diffuse +
                 specular * gl_FrontLightProduct[0].specular;
}
