#include "harness/isolation/worker_request.h"

#include <stdexcept>

#include "harness/text/numbers.h"

namespace glc {
namespace {

constexpr int kMaxSide = 8192;  // the loader's limit on `size` (cases/README.md)

long positive(const std::string& option, const std::string& text) {
  const std::optional<long> n = whole_number(text);
  if (!n || *n < 1)
    throw std::invalid_argument(option + " must be a whole number >= 1, got '" + text + "'");
  return *n;
}

}  // namespace

FramebufferSize parse_size(const std::string& option, const std::string& text) {
  const std::size_t x = text.find('x');
  const std::optional<long> w = whole_number(text.substr(0, x));
  const std::optional<long> h =
      x == std::string::npos ? std::nullopt : whole_number(text.substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1 || *w > kMaxSide || *h > kMaxSide)
    throw std::invalid_argument(option + " must be WxH with each side in 1.." +
                                std::to_string(kMaxSide) + " (e.g. 512x512), got '" + text + "'");
  return {static_cast<int>(*w), static_cast<int>(*h)};
}

std::vector<std::string> worker_arguments(const WorkerRequest& r) {
  std::vector<std::string> args = {r.case_path,
                                   "--backend",
                                   r.backend,
                                   "--result",
                                   r.result_dir,
                                   "--address-space-mib",
                                   std::to_string(r.address_space_mib)};
  if (r.repeat > 0) {
    args.push_back("--repeat");
    args.push_back(std::to_string(r.repeat));
  }
  if (r.size) {
    args.push_back("--size");
    args.push_back(std::to_string(r.size->width) + "x" + std::to_string(r.size->height));
  }
  if (r.softpipe_coverage) {
    args.push_back("--coverage");
    args.push_back("softpipe");
  }
  if (r.smooth_quad_diagonal) {
    args.push_back("--quads");
    args.push_back(*r.smooth_quad_diagonal == QuadDiagonal::v0_v2 ? "v0-v2" : "v1-v3");
  }
  if (r.builtin_state) {
    args.push_back("--probe");
    args.push_back("builtin-state");
  }
  if (r.egl_device) {
    args.push_back("--egl-device");
    args.push_back(std::to_string(*r.egl_device));
  }
  return args;
}

WorkerRequest parse_worker_arguments(const std::vector<std::string>& args) {
  WorkerRequest r;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (!a.starts_with("-")) {
      if (!r.case_path.empty())
        throw std::invalid_argument("one case at a time, got '" + r.case_path + "' and '" + a +
                                    "'");
      r.case_path = a;
      continue;
    }
    if (i + 1 == args.size()) throw std::invalid_argument(a + " needs a value");
    const std::string& v = args[++i];
    if (a == "--backend")
      r.backend = v;
    else if (a == "--result")
      r.result_dir = v;
    else if (a == "--repeat")
      r.repeat = static_cast<int>(positive(a, v));
    else if (a == "--size")
      r.size = parse_size(a, v);
    else if (a == "--address-space-mib")
      r.address_space_mib = positive(a, v);
    else if (a == "--coverage") {
      if (v != "softpipe" && v != "llvmpipe")
        throw std::invalid_argument("--coverage expects llvmpipe or softpipe, got '" + v + "'");
      r.softpipe_coverage = v == "softpipe";
    } else if (a == "--quads") {
      if (v != "v0-v2" && v != "v1-v3")
        throw std::invalid_argument("--quads expects v0-v2 or v1-v3, got '" + v + "'");
      r.smooth_quad_diagonal = v == "v0-v2" ? QuadDiagonal::v0_v2 : QuadDiagonal::v1_v3;
    } else if (a == "--probe") {
      if (v != "builtin-state")
        throw std::invalid_argument("--probe expects builtin-state, got '" + v + "'");
      r.builtin_state = true;
    } else if (a == "--egl-device") {
      const std::optional<long> device = whole_number(v);
      if (!device || *device < 0)
        throw std::invalid_argument("--egl-device expects a device index (0, 1, ...), got '" + v +
                                    "'");
      r.egl_device = static_cast<int>(*device);
    } else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (r.case_path.empty() || r.backend.empty() || r.result_dir.empty())
    throw std::invalid_argument("a worker needs CASE, --backend and --result");
  return r;
}

std::vector<std::string> serve_arguments(long address_space_mib) {
  return {"--serve", "--address-space-mib", std::to_string(address_space_mib)};
}

std::optional<long> parse_serve_arguments(const std::vector<std::string>& args) {
  if (args.empty() || args.front() != "--serve") return std::nullopt;
  if (args.size() != 3 || args[1] != "--address-space-mib")
    throw std::invalid_argument("--serve expects --address-space-mib N and nothing else");
  return positive(args[1], args[2]);
}

std::string request_line(const WorkerRequest& request) {
  std::string line;
  for (const std::string& a : worker_arguments(request)) {
    if (!line.empty()) line += '\t';
    for (const char c : a) {
      if (c == '\\')
        line += "\\\\";
      else if (c == '\t')
        line += "\\t";
      else if (c == '\n')
        line += "\\n";
      else
        line += c;
    }
  }
  return line;
}

WorkerRequest parse_request_line(const std::string& line) {
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\t') {
      args.emplace_back();
    } else if (c != '\\') {
      args.back() += c;
    } else if (i + 1 < line.size() &&
               (line[i + 1] == '\\' || line[i + 1] == 't' || line[i + 1] == 'n')) {
      const char e = line[++i];
      args.back() += e == 't' ? '\t' : e == 'n' ? '\n' : '\\';
    } else {
      throw std::invalid_argument("a request line's '\\' must be followed by \\, t or n");
    }
  }
  return parse_worker_arguments(args);
}

std::string answer_line(int code) {
  return "done " + std::to_string(code) + "\n";
}

std::optional<int> parse_answer_line(const std::string& line) {
  if (!line.starts_with("done ")) return std::nullopt;
  const std::optional<long> code = whole_number(line.substr(5));
  if (!code || *code < 0 || *code > 255) return std::nullopt;
  return static_cast<int>(*code);
}

}  // namespace glc
