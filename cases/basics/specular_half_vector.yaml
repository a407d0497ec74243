# Proves GL's specular term uses the half vector, (n . h)^s with h = VP + (0,0,1) normalized
# (spec 2.14.1), not the reflection vector (r . v)^s taught as the Phong model. Same scene as
# basics/specular_reflection, which uses the reflection form: GL's highlight is larger (n . h is
# the cosine of about half the angle r . v measures).
description: Specular highlight at shininess 32 with GL's half-vector model.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [1, 0.9, 1.1, 0]
material:
  diffuse: [0.2, 0.2, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
