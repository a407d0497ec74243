// Departures from OpenGL 2.1 that a Mesa driver is measured to make, which the reference can
// make on request so that a disagreement can be explained: when the reference with deviation X
// agrees with the driver where the plain reference does not, X accounts for every pixel of the
// difference (harness/explore/deviation_models.h, docs/explore.md "Explained by a modelled
// deviation"). These are NOT GL. With every flag false (the default) the reference computes
// exactly what the spec says, bit for bit as without this struct. Each flag names the recorded
// case whose known deviations give the evidence (docs/mesa-notes.md).
#pragma once

namespace glc {

struct ModelledDeviations {
  // VP_pli taken from the vertex's eye coordinates (x, y, z) without dividing by w, where spec
  // 2.14.1 uses the point the homogeneous vertex stands for. Mesa's ffvertex_prog.c subtracts
  // the undivided modelview * vertex. Recorded in cases/lights/vertex_w_positional.yaml.
  bool vp_from_undivided_vertex = false;
  // The spot cone tested strictly, PV . s > cos(c_rli), where spec 2.14.1 lights a vertex with
  // PV . s >= cos(c_rli). Mesa's ffvertex_prog.c: SLT(cos_cutoff, PV . s). Recorded in
  // cases/extremes/spot_cutoff_0_on_axis.yaml.
  bool strict_spot_cone = false;
  // With shininess 0 (front, and back when two-sided) and a light that has att_i spot_i (a spot
  // cutoff != 180, or a positional light with attenuation != (1, 0, 0)), Mesa's ffvertex_prog.c
  // writes n . VP_pli into every component of the LIT operand, so the specular factor
  // f_i (n (.) h_i)^0 = f_i becomes f_i (n . VP_pli)^clamp(n . VP_pli, -128, 128), in float, and
  // is multiplied by att_i spot_i even where that is 0 (an infinite power times 0 is NaN).
  // Recorded in cases/extremes/shininess_0_attenuated.yaml and shininess_0_spot.yaml.
  bool zero_shininess_lit = false;
  // With two-sided lighting, where Mesa takes the material per vertex (uniform_material_draws),
  // the back face's light products a_cm a_cli, d_cm d_cli and s_cm s_cli take the red of the back
  // material and the green and blue of the front one; the back's emission and a_cm a_cs, and the
  // alpha, stay the back's. Measured on Mesa 22.3.6 llvmpipe and softpipe through glBegin/glEnd
  // with front (0.1, 0.2, 0.3) and back (0.7, 0.6, 0.5) materials, for the ambient, diffuse and
  // specular products alike. Recorded in cases/two_side/back_material_second_draw.yaml.
  bool per_vertex_back_material = false;
  // With a GLSL program, on a draw whose material Mesa takes per vertex (uniform_material_draws),
  // the built-in material uniforms (gl_FrontMaterial, gl_BackMaterial and the products and scene
  // colour built from them) still hold the material of the last draw before it whose material
  // differs (draws of one state, such as a mesh's parts, reach Mesa as one buffer): the draw is
  // lit with that.
  // Recorded in cases/builtins/material_second_draw.yaml (glsl-gouraud, glsl-phong and
  // glsl-phong-builtins, measured on Mesa 22.3.6 llvmpipe).
  bool previous_draw_material = false;
  // The draws whose material Mesa holds as uniforms: draw i when bit i is set (draws past 63
  // follow bit 63); the others take it per vertex. zero_shininess_lit applies to the former,
  // per_vertex_back_material and previous_draw_material to the latter. Measured: through
  // glBegin/glEnd, with glMaterial sent before every draw as the replay does, a later draw may take
  // the material per vertex, because a glMaterial that reaches Mesa while the previous draw's
  // vertices are still buffered becomes a vertex attribute (and the material a per-vertex input of
  // the state key, check_active_shininess); two quads drawn one after the other show it on the
  // second (extremes/shininess_0_spot_two_draws, two_side/back_material_second_draw), a sphere then
  // a triangle on neither. Client arrays, buffer objects and display lists hold it as uniforms on
  // every draw.
  unsigned long long uniform_material_draws = ~0ull;

  // Without a sub-pixel grid (CoverageProfile::subpixel_bits == 0), a pixel centre on an edge two
  // triangles share, with the same colours on both sides, produced by neither triangle, where
  // spec 3.5.1 requires exactly one: the reference leaves those centres undefined (within
  // DrawEdges::coverage_tie_radius() of the edge). Recorded in
  // cases/rasterization/shared_edge_center.yaml (softpipe).
  bool unsnapped_shared_edge_crack = false;

  bool any() const {
    return vp_from_undivided_vertex || strict_spot_cone || zero_shininess_lit ||
           unsnapped_shared_edge_crack || per_vertex_back_material || previous_draw_material;
  }
  bool operator==(const ModelledDeviations&) const = default;
};

}  // namespace glc
