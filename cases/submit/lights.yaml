# Proves that the lighting state reaches every submit path (spec 2.14.1 for each light, 5.4 for
# glLight and glMaterial compiled into a display list and executed by glCallList): a sphere of
# triangle strips and a torus of quad strips, each with its own material, lit by a directional
# light, an attenuated positional light and a spotlight, under a local viewer and a separate
# specular colour. Each path is compared with the reference and, exactly, with immediate mode.
description: Three kinds of light and two materials on every submit path, strips and quad strips.
size: [64, 64]
projection:
  ortho: {left: -1.6, right: 1.6, bottom: -1.6, top: 1.6, near: -3, far: 3}
light_model:
  local_viewer: true
  color_control: separate_specular_color
lights:
  - index: 0
    diffuse: [0.6, 0.3, 0.2, 1]
    specular: [0.5, 0.5, 0.5, 1]
    position: [-1, 0.5, 1, 0]
  - index: 1
    diffuse: [0.2, 0.7, 0.3, 1]
    specular: [0.3, 0.6, 0.3, 1]
    position: [1.5, 1.5, 2, 1]
    constant_attenuation: 0.5
    linear_attenuation: 0.2
    quadratic_attenuation: 0.05
  - index: 2
    ambient: [0.05, 0.05, 0.1, 1]
    diffuse: [0.3, 0.3, 0.9, 1]
    position: [0, -2, 2, 1]
    spot_direction: [0, 1, -1]
    spot_cutoff: 40
    spot_exponent: 6
material:
  specular: [0.8, 0.8, 0.8, 1]
  shininess: 24
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 0.7, slices: 16, stacks: 8}}
    transform:
      - translate: [-0.7, 0.6, 0]
  - mesh: {torus: {major_radius: 0.55, minor_radius: 0.22, sides: 8, rings: 16}}
    transform:
      - translate: [0.6, -0.55, 0]
      - rotate: {angle: 35, axis: [1, 0, 0]}
    material:
      diffuse: [0.9, 0.6, 0.3, 1]
      emission: [0.05, 0, 0.05, 1]
      shininess: 64
expect:
  compare:
    - {expected: reference, actual: osmesa@arrays}
    - {expected: reference, actual: osmesa@vbo}
    - {expected: reference, actual: osmesa@display_list}
    - {expected: reference, actual: osmesa-softpipe@arrays}
    - {expected: reference, actual: osmesa-softpipe@vbo}
    - {expected: reference, actual: osmesa-softpipe@display_list}
    - {expected: reference, actual: egl@arrays}
    - {expected: reference, actual: egl@vbo}
    - {expected: reference, actual: egl@display_list}
    - {expected: osmesa, actual: osmesa@arrays, threshold: 0, edge: 0}
    - {expected: osmesa, actual: osmesa@vbo, threshold: 0, edge: 0}
    - {expected: osmesa, actual: osmesa@display_list, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@arrays, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@vbo, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@display_list, threshold: 0, edge: 0}
    - {expected: egl, actual: egl@arrays, threshold: 0, edge: 0}
    - {expected: egl, actual: egl@vbo, threshold: 0, edge: 0}
    - {expected: egl, actual: egl@display_list, threshold: 0, edge: 0}
  probes:
    - region: [0, 60, 3, 63]
      rgba: [0, 0, 0, 0]
      why: "top-left corner (x, y < -1.4 or > 1.4), outside the sphere and the torus: clear"
    - region: [60, 60, 63, 63]
      rgba: [0, 0, 0, 0]
      why: "top-right corner, outside both meshes: clear"
