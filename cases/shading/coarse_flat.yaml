# Proves flat shading of a lit mesh (spec 2.14.7): each triangle of a coarse 12x6 sphere (poles
# turned to +y and -y) takes the lit colour of its provoking vertex, so the facets show. Same
# scene as shading/coarse_gouraud and shading/coarse_phong.
description: A coarse lit sphere, flat shaded, shows its facets.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.4665, 0.483, 0.741, 0]
material:
  diffuse: [0.2, 0.3, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
shade_model: flat
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 12, stacks: 6}}
    transform:
      - rotate: {angle: -90, axis: [1, 0, 0]}
