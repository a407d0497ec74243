# Proves quadratic attenuation 1e6 with a light 0.001 above the centre vertex (spec 2.14.1): there
# k2 d^2 = 1, att = 1, n . VP = 1, 214; the next vertices, 0.125 away, get att = 6.4e-5 and show
# only the ambient 10. The result is a lit diamond around the centre.
description: Quadratic attenuation 1e6 lights only the vertex right under the light.
lights:
  - index: 0
    position: [0, 0, 0.001, 1]
    constant_attenuation: 0
    quadratic_attenuation: 1.0e+6
enable: [lighting]
draws:
  - mesh: {grid: {n: 16, size: 2}}
expect:
  probes:
    - region: [0, 0, 127, 55]
      rgba: [10, 10, 10, 255]
      why: "vertices >= 0.125 from the light's foot: att <= 1/(1e6*0.0156) = 6.4e-5, n.VP <=
        0.008: 0.04 + < 1e-6 -> 10"
    - region: [0, 72, 127, 127]
      rgba: [10, 10, 10, 255]
      why: "as below the centre: att <= 6.4e-5 at every vertex: 0.04 -> 10"
    - at: [63, 63]
      rgb: [201, 201, 201]
      shading: vertex  # Gouraud interpolation decides the value; Phong shading differs
      why: "centre vertex: k2 d^2 = 1e6*0.001^2 = 1, att 1, n.VP 1: 0.84; its neighbours 0.04;
        Gouraud 15/16, 1/16: 0.84*0.9375 + 0.04*0.0625 = 0.79 -> 201"
    - at: [63, 64]
      rgb: [189, 189, 189]
      shading: vertex  # Gouraud interpolation decides the value; Phong shading differs
      why: "Gouraud 7/8 of the centre vertex (0.84), 1/16 each of (-0.125,0) and (0,0.125) (0.04):
        0.74 -> 189"
