#include "harness/cli/render_worker.h"

#include <cstdio>

#include "harness/backends/catalog.h"
#include "harness/backends/child_process.h"
#include "harness/backends/render_info.h"
#include "harness/case/load_case.h"

namespace glc {
namespace {

constexpr int kOk = 0, kFailed = 1, kBadInput = 2, kNotSupported = 3;

}  // namespace

int render_worker(const RenderArgs& args, ImageWriter write_image) {
  if (!die_with_parent()) return kFailed;
  std::unique_ptr<Backend> backend = backend_for(args);
  if (!backend) {
    std::fprintf(stderr, "unknown backend '%s' (known: %s)\n", args.backend.c_str(),
                 known_backend_list().c_str());
    return kBadInput;
  }
  LoadedCase loaded;
  try {
    loaded = load_case(args.case_path, "cases", backend_vocabulary());
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  }
  try {
    limit_own_address_space(args.isolation.address_space_mib);  // before Mesa is loaded
    const RenderResult result = backend->render(loaded.scene);
    if (!args.info_path.empty()) write_render_info(args.info_path, result);
    if (result.failure) {
      std::fprintf(stderr, "%s: %s: %s\n", args.backend.c_str(),
                   failure_kind_name(result.failure->kind), result.failure->message.c_str());
      return result.failure->kind == RenderFailure::Kind::not_supported ? kNotSupported : kFailed;
    }
    write_image(args.output, *result.image);
    return kOk;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform render: %s\n", e.what());
    return kFailed;
  }
}

}  // namespace glc
