// A worker's side of the protocol of worker_request.h: load the case, limit the address space,
// render in this process (once, or a warm-up and N timed renders), and leave the info file, the
// image and the times for the parent. glconform-worker is this and nothing else; glconform
// runs it for `glconform worker ...`.
#pragma once

#include <string>
#include <vector>

namespace glc {

// `args` follow the word `worker`. With `--serve --address-space-mib N` the worker serves one
// request a line until stdin ends (worker_request.h), answering each with the code below. Exit 0
// when the render (every render) succeeded; 1 when one failed (described in info.txt); 2 for bad
// arguments or a bad case (on stderr); 3 when the backend cannot render here (not_supported, in
// info.txt).
int worker_main(const std::vector<std::string>& args);

}  // namespace glc
