#include "harness/isolation/render_info.h"

#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace glc {
namespace {

using Kind = RenderFailure::Kind;

constexpr std::array<std::pair<Kind, const char*>, 6> kKindNames = {{
    {Kind::not_supported, "not_supported"},
    {Kind::gl_error, "gl_error"},
    {Kind::compile_error, "compile_error"},
    {Kind::crash, "crash"},
    {Kind::timeout, "timeout"},
    {Kind::other, "other"},
}};

std::optional<Kind> kind_named(const std::string& name) {
  for (const auto& [kind, n] : kKindNames)
    if (name == n) return kind;
  return std::nullopt;
}

// "key value" -> value, when the line starts with key.
std::optional<std::string> value_of(const std::string& line, const std::string& key) {
  if (line.rfind(key + " ", 0) != 0) return std::nullopt;
  return line.substr(key.size() + 1);
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

const char* failure_kind_name(Kind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return "other";
}

const char* failure_kind_text(Kind kind) {
  switch (kind) {
    case Kind::not_supported:
      return "not supported";
    case Kind::gl_error:
      return "GL error";
    case Kind::compile_error:
      return "compile error";
    case Kind::crash:
      return "crash";
    case Kind::timeout:
      return "timeout";
    case Kind::other:
      return "error";
  }
  return "error";
}

void write_render_info(const std::string& path, const RenderResult& result) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << "status " << (result.failure ? failure_kind_name(result.failure->kind) : "ok") << "\n"
      << "renderer " << one_line(result.renderer) << "\n"
      << "version " << one_line(result.version) << "\n"
      << "seconds " << result.seconds << "\n"
      << "message\n"
      << (result.failure ? result.failure->message : "");
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write the render's information");
}

std::optional<RenderResult> read_render_info(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string status, renderer, version, seconds, marker;
  if (!std::getline(in, status) || !std::getline(in, renderer) || !std::getline(in, version) ||
      !std::getline(in, seconds) || !std::getline(in, marker) || marker != "message")
    return std::nullopt;
  const auto status_value = value_of(status, "status");
  const auto renderer_value = value_of(renderer, "renderer");
  const auto version_value = value_of(version, "version");
  const auto seconds_value = value_of(seconds, "seconds");
  if (!status_value || !renderer_value || !version_value || !seconds_value) return std::nullopt;
  RenderResult result;
  result.renderer = *renderer_value;
  result.version = *version_value;
  result.seconds = std::strtod(seconds_value->c_str(), nullptr);
  if (*status_value == "ok") return result;
  const std::optional<Kind> kind = kind_named(*status_value);
  if (!kind) return std::nullopt;
  std::ostringstream message;
  message << in.rdbuf();
  result.failure = RenderFailure{*kind, message.str()};
  return result;
}

}  // namespace glc
