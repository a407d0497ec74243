#include "harness/builtins/builtin_readback.h"

#include <algorithm>

#include "harness/backends/framebuffer.h"
#include "harness/backends/gl_replay.h"
#include "harness/backends/gl_state_replay.h"
#include "harness/backends/glsl_program.h"
#include "harness/backends/osmesa_context.h"
#include "harness/builtins/builtin_members.h"

namespace glc {
namespace {

using Kind = RenderFailure::Kind;

constexpr const char* kVertexShader =
    "#version 120\n"
    "// The probe's points go straight to clip coordinates: the matrices are read, not used.\n"
    "void main() { gl_Position = gl_Vertex; }\n";

// Texel x of the row holds member x: one test per member, so that every member is read by its
// own name, as a shader author writes it. The tests are not chained with else: llvmpipe nests
// control flow at most 80 deep, and a deeper else-if chain read zeros past that depth.
std::string fragment_shader() {
  std::string s =
      "#version 120\n"
      "void main() {\n"
      "  int member = int(gl_FragCoord.x);\n"
      "  vec4 value = vec4(0.0);\n";
  const std::vector<BuiltinMember>& members = builtin_members();
  for (std::size_t i = 0; i < members.size(); ++i)
    s += "  if (member == " + std::to_string(i) + ") value = " + members[i].glsl + ";\n";
  s += "  gl_FragColor = value;\n}\n";
  return s;
}

// One point per member at the centre of texel (member, row), in clip coordinates. Points are
// never culled (spec 2.14.6 culls polygons), so the draw's cull state cannot hide a texel.
void draw_probe_points(const GlApi& gl, int members, int rows, int row) {
  gl.glBegin(GL_POINTS);
  for (int i = 0; i < members; ++i)
    gl.glVertex4f(static_cast<float>((i + 0.5) / members * 2 - 1),
                  static_cast<float>((row + 0.5) / rows * 2 - 1), 0.0f, 1.0f);
  gl.glEnd();
}

}  // namespace

ReadbackOrFailure read_builtin_state(const GlContext& context, const Scene& scene) {
  const GlApi& gl = context.gl();
  const int members = static_cast<int>(builtin_members().size());
  const int rows = static_cast<int>(scene.draws.size());
  ReadbackOrFailure out;
  if (rows == 0) {
    out.readback = BuiltinReadback{{}, context.renderer(), context.version()};
    return out;
  }
  const ProgramOrFailure program = build_program(
      gl, {"builtin_probe.vert", kVertexShader, "builtin_probe.frag", fragment_shader()});
  if (program.failure) {
    out.failure = program.failure;
    return out;
  }
  std::vector<float> values;
  {
    // No depth buffer: the draws' depth test passes every probe point.
    const Framebuffer target(gl, members, rows, FramebufferFormat::rgba32f);
    if (!target.error().empty()) {
      out.failure = RenderFailure{Kind::not_supported, target.error()};
    } else {
      gl.glDisable(GL_DITHER);
      gl.glViewport(0, 0, members, rows);
      gl.glClearColor(0, 0, 0, 0);
      gl.glClear(GL_COLOR_BUFFER_BIT);
      for (int d = 0; d < rows && !out.failure; ++d) {
        const Draw& draw = scene.draws[static_cast<std::size_t>(d)];
        if (auto f = replay_draw_state(gl, draw)) {
          out.failure = f;
          break;
        }
        const Rgba c = draw.vertices.empty() ? Rgba(1, 1, 1, 1) : draw.vertices.front().color;
        gl.glColor4f(static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
                     static_cast<float>(c.a));
        draw_probe_points(gl, members, rows, d);
        out.failure = check_gl_error(gl, "built-in state probe, draw " + std::to_string(d));
      }
      if (!out.failure) values = target.read_floats();
    }
  }
  gl.glUseProgram(0);
  gl.glDeleteProgram(program.program);
  if (out.failure) return out;
  BuiltinReadback readback{{}, context.renderer(), context.version()};
  for (int d = 0; d < rows; ++d) {
    std::vector<BuiltinTexel> row(static_cast<std::size_t>(members));
    for (int i = 0; i < members; ++i)
      for (int k = 0; k < 4; ++k)
        row[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] =
            values[(static_cast<std::size_t>(d) * members + i) * 4 + k];
    readback.draws.push_back(std::move(row));
  }
  out.readback = std::move(readback);
  return out;
}

ReadbackOrFailure read_builtin_state(const Scene& scene) {
  const int members = static_cast<int>(builtin_members().size());
  ContextOrFailure c = create_osmesa_context(
      GalliumDriver::llvmpipe, members, std::max<int>(1, static_cast<int>(scene.draws.size())));
  ReadbackOrFailure out;
  if (c.failure) {
    out.failure = c.failure;
    return out;
  }
  return read_builtin_state(*c.context, scene);
}

}  // namespace glc
