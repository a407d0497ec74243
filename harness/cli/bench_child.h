// Timing a Mesa backend in a child process, as the suite renders it (isolated_render.h): the
// driver is chosen per process through the environment Mesa reads, and a driver crash ends
// the child, not the sweep. Unlike the suite's child, which renders once, the timing child
// renders the warm-up and every timed render in one process, so the warm-up warms what the
// timed renders then use.
//
// The child is this program run as `glconform bench --worker CASE --backend B --repeat N
// [--size WxH] --result DIR`; it leaves DIR/info.txt (render_info.h, of its last render or its
// failure), DIR/times.txt (one line of seconds per timed render) and DIR/image.rgba
// (raw_image.h, the last image).
#pragma once

#include <optional>
#include <string>

#include "harness/cli/bench_options.h"
#include "harness/cli/bench_timing.h"

namespace glc {

// Never throws for anything the child does: a crash, a timeout or a failed render is the
// result's failure.
TimedRender time_in_child(const std::string& case_path, const std::string& backend, int repeat,
                          const std::optional<FramebufferSize>& size);

// The child's side; `args` follow --worker. Exit 0 when every render succeeded, 1 when one
// failed (described in info.txt), 2 for bad arguments or a bad case.
int bench_worker(const Args& args);

}  // namespace glc
