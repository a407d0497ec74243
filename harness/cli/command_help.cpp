// The text of `glconform COMMAND --help`, one per row of the command table (cli.cpp): usage,
// every option with its default, and the exit codes, as docs/architecture.md "Command line"
// states them.
#include "harness/cli/command_help.h"

namespace glc {

const char* const kRunHelp = R"(usage: glconform run [PATHS...] [options]

Renders every case under PATHS (files or folders; default: the cases root) on every backend it
compares, compares each pair, prints progress and a summary table, and writes DIR/report.html
and DIR/results.json. Every case is loaded first: one bad case stops the run before anything
renders. Mesa renders run in child processes with a 30 s limit each. A case compared on a GL
backend also gets its GLSL built-in uniforms read back at every draw and checked against the
spec's values, as the record "spec vs builtin-state" (docs/builtin-state.md); with --backends,
only when a GLSL backend is listed.

options:
  --backends A,B     only these backends (default: every backend each case compares)
  --filter RE        only cases whose name matches the ECMAScript regex RE (default: all)
  --shard I/N        only the I-th of N equal slices of the cases, 1-based (default: 1/1)
  -j N, --jobs N     cases rendered at once (default: 1)
  --out DIR          report folder (default: report)
  --junit FILE       also write a JUnit XML file, one testcase per case x backend (default: none)
  --cases-root DIR   folder case names are relative to (default: cases)
  -h, --help         this text

exit: 0 every comparison passed or failed as a recorded known deviation; 1 any failure (a
      hand-derived probe included: probe-fail; a built-in uniform off its spec value and not a
      recorded deviation), crash, timeout or unexpected pass; 2 bad input (options or a case),
      nothing written; 4 a file of the report (results.json, report.html, the JUnit file, an
      image) could not be written, e.g. on a full disk: the file and the error are printed,
      and the run stops
)";

const char* const kMergeHelp =
    R"(usage: glconform merge DIR... --out DIR [--junit FILE] [--allow-incomplete]
       glconform merge CLASS_DIR... --rubric RUBRIC.yaml --out DIR [--cases-root DIR]

Joins the reports of the shards of one run (`glconform run --shard I/N --out DIR`, one folder
each, as CI matrix jobs or job array tasks leave them) into the report one run would have
written: the statuses, counts and per-pair table of a single run, its cases in the same order.
Reads every DIR/results.json and checks the set first: each shard 1..N present exactly once,
all from the same N, each complete, no case in two shards, every image present. Then links (or
copies) each shard's images into DIR/images/ and writes DIR/results.json, DIR/report.html and
the JUnit file with the writers `run` uses. See docs/sharding.md.

Class folders (`glconform grade --shard I/N --out CLASS_DIR`, each holding grade.json) are
joined the same way, with the rubric they were graded with: every shard present once, no
student in two; then each student's folders are linked (or copied) into DIR and DIR/class.csv,
DIR/index.html and DIR/grade.json are written over the whole class.

options:
  --out DIR            the merged report's folder (required; not one of the shards)
  --junit FILE         also write a JUnit XML file (default: none)
  --allow-incomplete   admit shards whose run was interrupted; the merged report is marked
                       incomplete (default: refused)
  --rubric FILE        the rubric of the class folders (required for them, refused otherwise)
  --cases-root DIR     folder the rubric's case paths are relative to (default: cases)
  -h, --help           this text

exit: 0 every comparison passed or failed as a recorded known deviation; 1 any failure, crash,
      timeout or unexpected pass in the merged report, or a merged report that is incomplete;
      2 bad input (options, a folder without results.json, a shard missing, given twice, from
      another split or incomplete, a case in two shards, an image missing), nothing written;
      4 a file of the merged report (an image, results.json, report.html, the JUnit file)
      could not be written
)";

const char* const kRenderHelp = R"(usage: glconform render CASE --backend B -o OUT.png [options]

Renders one case on one backend and writes the image as a PNG (top row first). Mesa backends
render in a child process.

options:
  -b B, --backend B  the backend (required), one of:
                     {backends}
  -o F, --output F   the PNG to write (required)
  --timeout S        seconds before a Mesa render is killed, in (0, 3600] (default: 30)
  --egl-device N     egl only: render on EGL device N (EGL_EXT_platform_device) instead of the
                     surfaceless platform
  -h, --help         this text

exit: 0 written; 1 the render failed (crash, timeout, driver error); 2 bad input, nothing
      written; 3 the backend is not supported on this machine
)";

const char* const kDiffHelp = R"(usage: glconform diff A.png B.png [options]

Compares two PNG images per channel, A as expected and B as actual, and prints the statistics
(max, mean, RMSE, PSNR, pixels over the threshold, the worst pixel in GL window coordinates).

options:
  --threshold N      largest per-channel difference in LSB that still matches (default: 1)
  --edge N           excuse a difference that a pixel within N pixels matches (default: 0,
                     off; a PNG carries no edge mask, so every pixel may be excused)
  --mask MASK.png    write the mask of the pixels that failed, as a PNG
  -o HEAT.png        write a heatmap of the differences
  -h, --help         this text

exit: 0 pass; 1 warn (every pixel over the threshold excused by --edge); 2 fail; 3 size
      mismatch; 4 file error or bad usage (the codes of OpenImageIO's idiff)
)";

const char* const kGoldensHelp = R"(usage: glconform goldens --check | --update [CASES...] [options]

Renders every case (default: all of the cases root) on the reference and compares the image
exactly with its golden PNG, or rewrites the goldens that differ. Needs no GL.

options:
  --check            compare and list every golden that is missing or differs
  --update           rewrite missing and differing goldens, each atomically; refused when
                     CI=true
  --goldens DIR      the goldens folder (default: goldens)
  --cases-root DIR   folder case names are relative to (default: cases)
  -h, --help         this text

exit: 0 every golden matches (--check) or was written (--update); 1 a golden is missing or
      differs, or could not be written, or a render fails a probe of its case (expect.probes:
      no golden is written from it); 2 bad input or --update under CI=true
)";

const char* const kGradeHelp =
    R"(usage: glconform grade SUBMISSIONS --rubric RUBRIC.yaml --out DIR [options]
       glconform grade --submission DIR --rubric RUBRIC.yaml --results FILE [options]

Grades a class: SUBMISSIONS holds one folder per student with the shaders the rubric names;
each item of the rubric renders a case with the student's shaders and compares it with the
reference. Writes each student's folder DIR/students/ID/ (report.html, Gradescope's
results.json, images), the staff's view DIR/staff/ID/, DIR/class.csv and DIR/index.html;
regrading some students into DIR keeps the others' rows. With --submission, grades one folder
in Gradescope's layout (the shaders in DIR itself) and writes only FILE, in Gradescope's
format. A student's remaining items are not rendered after one times out. Everything is
checked before anything is graded. See examples/grading/README.md.

options:
  --rubric FILE      the rubric (required)
  --out DIR          where the class's reports go (required for a class)
  --submission DIR   grade this one submission folder (Gradescope: /autograder/submission)
  --results FILE     its Gradescope results.json (with --submission)
  -j N, --jobs N     students graded at once (default: 1)
  --timeout S        seconds before one render is killed, in (0, 3600] (default: the rubric's)
  --cases-root DIR   folder the rubric's case paths are relative to, after the rubric's own
                     folder and its cases_root (default: cases)
  --shard I/N        grade only the students shard I of N holds (a hash of the id, stable
                     across runs); join the class folders with `glconform merge --rubric`
  -h, --help         this text

exit: 0 graded, whatever the students scored; 1 the expected images or the class files (or
      FILE) could not be made; 2 bad input (options, rubric, submissions), nothing written
)";

const char* const kStabilityHelp = R"(usage: glconform stability [CASES...] [options]

Numerical stability at the extremes (docs/stability.md). For each case (default: the folder
extremes under the cases root): the float reference against the double one, per vertex and
Phong (max LSB, share of pixels, the worst pixel and the term of the lighting equation that
carries it); each Mesa backend against the double reference of its shading; and every NaN or
infinity met in the vertex stage or the lighting factors, in float and in double. None may reach
the output; pixels whose value the spec leaves undefined are marked and left out. Writes FILE
(Markdown) and checks the report's invariants.

options:
  --backends A,B     Mesa backends to compare, or none (default: every Mesa backend)
  --out FILE         the report (default: stability.md)
  --cases-root DIR   folder case names are relative to (default: cases)
  -h, --help         this text

exit: 0 written and every invariant holds; 1 an invariant failed or a file could not be
written; 2 bad input, nothing written
)";

const char* const kBenchHelp = R"(usage: glconform bench [CASES...] [options]
       glconform bench --sweep [sweep options]
       glconform bench --features [--size WxH] [--repeat N] [--out DIR]

Times every case x backend (default: the built-in bench scenes) after one warm-up render, each
Mesa backend in a worker process of its own, and measures each image's error against the double-precision
reference of the same shading. Writes DIR/bench.csv and DIR/bench.svg and prints a table of
time ratios to the reference timed in the same run.

options:
  --backends A,B     only these backends (default: every backend)
  --repeat N         timed renders per case x backend (default: 5)
  --size WxH         override every case's size, each side 1..8192 (default: the case's)
  --out DIR          output folder (default: bench)
  --cases-root DIR   folder case names are relative to (default: cases)
  -h, --help         this text

--sweep measures every shading against the analytic ground truth of its scene instead
(docs/accuracy.md): scene x shading x tessellation x precision x backend x size, the median
of --repeat renders after a warm-up, wall and CPU time, RMSE and max error in LSB. Writes
DIR/sweep.csv, DIR/sweep.md and DIR/sweep.svg and prints where each method stops paying.
sweep options:
  --scenes A,B       sphere, torus, plane (default: all three)
  --slices N,M       tessellations, each 4..1024 (default: 8,32)
  --sizes N,M        square framebuffer sides, each 1..8192 (default: 128)
  --shadings A,B     flat, gouraud, phong (default: all three)
  --precisions A,B   double, float: the reference's (default: both; Mesa is float)
  --backends A,B     reference, reference-phong, reference-float, reference-phong-float,
                     osmesa, osmesa-softpipe, glsl-gouraud, glsl-phong (default: all)

--features times the double reference on one sphere with 1 light, 8 lights, a spot, attenuation
and lighting off, per vertex and per fragment: the whole render and the lighting stage alone,
at --size (its width, square; default 512) x --repeat. Writes DIR/features.md.

exit: 0 measured and written; 1 a render or a file failed; 2 bad input, nothing written
)";

const char* const kCoverageHelp = R"(usage: glconform coverage [PATHS...] [options]

Loads every case under PATHS (files or folders; default: the cases root) and prints a table of
what the cases exercise: every glLight parameter of every light, every glMaterial parameter per
face, every glLightModel parameter, every colour-material face x mode, the enables, shade model,
front face, cull face, the glBegin modes, the projection, view, transform and mesh forms, and
the boundary values of the lighting equation (spot cutoff 0 and 90, a vertex on the spot axis,
shininess 0 and 128, a terminator inside a primitive, a light at a vertex, ...). A row counts a
case whose state sets a value other than the GL default where it takes effect, or whose
geometry reaches the boundary, evaluated in double. Rows no case reaches are flagged NOT
REACHED. Renders nothing. See docs/coverage.md.

options:
  --out DIR          also write DIR/coverage.md and DIR/coverage.json (default: none)
  --cases-root DIR   folder case names are relative to (default: cases)
  -h, --help         this text

exit: 0 every row is reached; 1 a row is not reached; 2 bad input (options or a case), nothing
      written; 4 coverage.md or coverage.json could not be written
)";

const char* const kExploreHelp = R"(usage: glconform explore [options]

Generates random scenes over the state space of the case format (every glLight parameter on all
eight lights, glMaterial per face, the light model, colour material in every mode and face, the
enables, shading, facing, primitives, meshes, transforms and projections, mixing uniform values
with the spec's boundary values), renders each on the reference and on every pair `run`
compares, with the comparer's rules, and runs the built-in state probe where a GLSL backend is
compared. Scenes whose picture the spec leaves open (a non-convex polygon, a clipped smooth
one) are not judged. A Mesa disagreement that the reference reproduces with Mesa's modelled
deviations (the zero-shininess LIT, the strict spot cone, VP from the undivided vertex,
softpipe's shared-edge crack, the per-vertex back material, and for the GLSL programs the
previous draw's material), or a built-ins backend's that the probe's recorded deviations
account for, is counted as explained. Each other disagreement is minimized (draws, lights, vertices and state keys
dropped, numbers rounded, the image shrunk, the same pair still failing and still unexplained)
and grouped by signature: the pair and the state keys the minimizer could not remove. Findings
that are a deviation recorded in the suite (expect.known_deviations) are counted apart. See
docs/explore.md.

options:
  --budget T         how long new scenes start: 90s, 10m, 1h (default: 10m)
  --seed S           the run's seed, a whole number; the same seed gives the same scenes
                     (default: 1)
  --out DIR          DIR/findings/*.yaml, DIR/images/, DIR/report.md (default: explore)
  -j N, --jobs N     scenes judged at once (default: 1)
  --backends A,B     only these actual sides (default: every backend `run` compares by default)
  --scenes N         stop after N scenes (default: no limit but the budget)
  --first-scene I    start at scene I of the seed's sequence, to repeat one scene of a run
                     (default: 0)
  --known DIR|none   cases whose recorded deviations are recognised (default: cases)
  --minimize-per-group N  hits of one pair and feature set minimized before the rest are
                     counted unminimized (default: 2)
  --minimize-tests N  the most candidate cases one minimization tries (default: 400)
  -h, --help         this text

exit: 0 no new finding (none, or recorded deviations only); 1 a new finding, or a generated
      scene the loader refused; 2 bad input, nothing written; 4 the report could not be written
)";

const char* const kViewHelp = R"(usage: glconform view CASE [options]

Opens a window showing the case as a backend renders it, 1:1, and reloads the case whenever its
file changes (a bad edit keeps the last good image and prints the error). Needs an X display.
keys: 1-9 and 0 choose a backend (0 the tenth), D toggles the diff against the reference, Esc quits.

options:
  --backend B        the backend shown first (default: reference)
  --diff             start in the diff view
  --frames N         draw N frames, then exit (for scripts and tests)
  --screenshot F     on exit, write what the window shows as a PNG
  -h, --help         this text

exit: 0 closed; 1 a render failed; 2 bad input; 3 no display could be opened
)";

const char* const kWorkerHelp = R"(usage: glconform worker CASE --backend B --result DIR [options]

Internal: the child process of an isolated render or timing run, started by glconform itself
(glconform-worker is the same program without the rest). It renders CASE on B in this
process and leaves DIR/info.txt, DIR/image.rgba and, with --repeat, DIR/times.txt. See
docs/architecture.md "Isolation of Mesa renders".

options:
  --repeat N             one warm-up, then N timed renders (default: 0, render once)
  --size WxH             override the case's size
  --address-space-mib N  this process's address-space limit (default: 4096)
  --egl-device N         egl only: render on EGL device N
  -h, --help             this text

exit: 0 rendered; 1 the render failed (in info.txt); 2 bad arguments or a bad case; 3 the
      backend cannot render here
)";

}  // namespace glc
