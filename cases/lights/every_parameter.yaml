# Proves every glLight parameter on every light at once (spec 2.14.1, table 2.10): eight
# positional spotlights, each set away from all ten of its defaults (colours, a position with
# w = 0.5, 1, 2 or 4, a spot direction of length other than 1, which the spec normalizes, an
# exponent, a cutoff, three attenuation factors), each straight above its own 0.3 x 0.3 quad at
# height 1. Every corner of a quad is 11.98 degrees off its light's axis (inside the 14..17
# degree cones) and at 19.3 degrees or more off every other light's axis, so each quad is lit by
# one light only, equally at its four corners.
description: Eight spotlights, every glLight parameter set on each, each lighting its own quad.
material:
  specular: [0.5, 0.5, 0.5, 1]
  shininess: 10
enable: [lighting]
lights:
  - index: 0
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.9, 0.3, 0.3, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [-0.75, 0.5, 1, 1]
    spot_direction: [0, 0, -2]
    spot_exponent: 1
    spot_cutoff: 14
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
  - index: 1
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.3, 0.9, 0.3, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [-0.5, 1, 2, 2]
    spot_direction: [0, 0, -0.5]
    spot_exponent: 2
    spot_cutoff: 15
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
  - index: 2
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.3, 0.3, 0.9, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [0.25, 0.5, 1, 1]
    spot_direction: [0, 0, -3]
    spot_exponent: 4
    spot_cutoff: 16
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
  - index: 3
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.9, 0.9, 0.3, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [1.5, 1, 2, 2]
    spot_direction: [0, 0, -1.5]
    spot_exponent: 8
    spot_cutoff: 17
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
  - index: 4
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.9, 0.3, 0.9, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [-0.75, -0.5, 1, 1]
    spot_direction: [0, 0, -4]
    spot_exponent: 16
    spot_cutoff: 14
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
  - index: 5
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.3, 0.9, 0.9, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [-0.5, -1, 2, 2]
    spot_direction: [0, 0, -0.25]
    spot_exponent: 32
    spot_cutoff: 15
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
  - index: 6
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.8, 0.6, 0.4, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [0.125, -0.25, 0.5, 0.5]
    spot_direction: [0, 0, -2.5]
    spot_exponent: 64
    spot_cutoff: 16
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
  - index: 7
    ambient: [0.1, 0.1, 0.1, 1]
    diffuse: [0.5, 0.5, 0.9, 1]
    specular: [0.3, 0.3, 0.3, 1]
    position: [3, -2, 4, 4]
    spot_direction: [0, 0, -5]
    spot_exponent: 3
    spot_cutoff: 17
    constant_attenuation: 0.5
    linear_attenuation: 0.25
    quadratic_attenuation: 0.125
draws:
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.75, 0.5, 0]}]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.25, 0.5, 0]}]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.25, 0.5, 0]}]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.75, 0.5, 0]}]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.75, -0.5, 0]}]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.25, -0.5, 0]}]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.25, -0.5, 0]}]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.75, -0.5, 0]}]
expect:
  probes:
    - region: [8, 88, 23, 103]
      rgba: [254, 122, 122, 255]
      shading: vertex
      why: "light 0, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        14): spot = (1/d)^1 = 0.97823, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP = 1/d,
        (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) = (0.9963,
        0.4780, 0.4780)"
    - region: [40, 88, 55, 103]
      rgba: [119, 249, 119, 255]
      shading: vertex
      why: "light 1, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        15): spot = (1/d)^2 = 0.95694, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP = 1/d,
        (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) = (0.4685,
        0.9755, 0.4685)"
    - region: [72, 88, 87, 103]
      rgba: [115, 115, 238, 255]
      shading: vertex
      why: "light 2, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        16): spot = (1/d)^4 = 0.91573, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP = 1/d,
        (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) = (0.4500,
        0.4500, 0.9352)"
    - region: [104, 88, 119, 103]
      rgba: [219, 219, 106, 255]
      shading: vertex
      why: "light 3, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        17): spot = (1/d)^8 = 0.83856, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP = 1/d,
        (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) = (0.8598,
        0.8598, 0.4155)"
    - region: [8, 24, 23, 39]
      rgba: [185, 90, 185, 255]
      shading: vertex
      why: "light 4, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        14): spot = (1/d)^16 = 0.70319, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP =
        1/d, (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) =
        (0.7274, 0.3548, 0.7274)"
    - region: [40, 24, 55, 39]
      rgba: [67, 133, 133, 255]
      shading: vertex
      why: "light 5, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        15): spot = (1/d)^32 = 0.49447, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP =
        1/d, (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) =
        (0.2614, 0.5234, 0.5234)"
    - region: [72, 24, 87, 39]
      rgba: [66, 55, 44, 255]
      shading: vertex
      why: "light 6, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        16): spot = (1/d)^64 = 0.24450, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP =
        1/d, (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) =
        (0.2574, 0.2142, 0.1711)"
    - region: [104, 24, 119, 39]
      rgba: [159, 159, 244, 255]
      shading: vertex
      why: "light 7, every corner at d = sqrt(1.045) = 1.02225 from it, 11.98 deg off the axis (<
        17): spot = (1/d)^3 = 0.93611, att = 1/(0.5 + 0.25 d + 0.125 d^2) = 1.12843, n.VP = 1/d,
        (n.h)^10 = 0.94675; 0.04 + att spot (0.1*0.2 + d_cli*0.8/d + 0.3*0.5*0.94675) = (0.6245,
        0.6245, 0.9551)"
