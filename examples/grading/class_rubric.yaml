# Assignment 4: OpenGL 2.1's whole lighting equation (spec 2.14.1) per fragment: all 8 lights,
# positional and directional, attenuation, spotlights, two-sided lighting, emission and the
# global ambient. Each item is a case that exposes at least one typical mistake of
# docs/mistakes.md (named after it), so a failing student is told which one; peggy_complete
# passes them all. Every case is compared with the CPU reference's per-fragment rendering.
title: "Assignment 4: the complete OpenGL lighting equation, per fragment"
shaders: {vertex: phong.vert, fragment: phong.frag}
timeout: 5           # seconds per render; an honest render takes under 1 s on llvmpipe
expected: reference-phong
cases_root: ../../cases   # the repository's cases, found from wherever glconform runs
visibility: visible
items:
  # The global ambient on a sphere's unlit side (no_global_ambient).
  - case: basics/ambient_diffuse
    points: 2
  # A light's own ambient lifts the unlit side (no_light_ambient, no_clamp).
  - case: ambient/light_ambient
    points: 2
  # Emission (no_emission).
  - case: emission/plus_diffuse
    points: 2
  # The highlight with GL's half vector (reflection_specular).
  - case: basics/specular_32
    points: 3
  # A wide highlight that reaches past the terminator (specular_without_diffuse_gate).
  - case: basics/specular_1
    points: 2
  # Per-fragment lighting on a coarse, rotated mesh (per_vertex_lighting,
  # unnormalized_interpolated_normal, object_space_light).
  - case: shading/coarse_phong
    points: 3
  # Normals under a non-uniform scale (modelview_normal). Under GL_NORMALIZE a shader that
  # normalizes only the interpolated normal is as right as one that also normalizes per vertex
  # (README "Partial credit and accepted readings"); the threshold stays 1 LSB.
  - case: normalize/non_uniform
    points: 2
    accept: [per_fragment_normalize]
  # A positional light's distance attenuation (no_attenuation).
  - case: basics/attenuation
    points: 2
  # A spotlight's cone (no_spot).
  - case: basics/spotlight
    points: 2
  # Three lights whose contributions add up (first_light_only).
  - case: basics/several_lights
    points: 2
  # Light 1 alone: light 0, disabled, keeps its white default (all_lights_enabled).
  - case: lights/light_1
    points: 2
  # Two-sided lighting with a distinct back material (one_sided).
  - case: two_side/back_material
    points: 2
  # The inside of a sphere, lit with the back material; under the identity modelview a light
  # taken in object coordinates is the same light, so one_sided is named alone here.
  - case: two_side/sphere_inside
    points: 2
