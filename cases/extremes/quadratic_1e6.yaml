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
