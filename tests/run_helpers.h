// Helpers for the tests that drive build/glconform as a user does: fresh folders under the
// build tree, case files written on the spot, the program run through the shell.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace glc::test {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `environment` is a prefix such as "CI=true"; `arguments` follow the program's name.
inline CommandResult run_glconform(const std::string& arguments,
                                   const std::string& environment = "") {
  const std::string command =
      environment + " '" + std::string(GLC_PROGRAM) + "' " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// GLC_BINARY_DIR/test-output/NAME, emptied.
inline fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(GLC_BINARY_DIR) / "test-output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A small lit sphere case with a highlight; `extra` is appended (e.g. an expect: block).
inline std::string sphere_case(const std::string& extra = "") {
  return "description: A lit sphere for the runner's tests.\n"
         "size: [32, 32]\n"
         "projection:\n  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, "
         "far: 2}\n"
         "lights:\n  - index: 0\n    position: [1, 1, 1, 0]\n"
         "material:\n  diffuse: [0.2, 0.2, 0.8, 1]\n  specular: [1, 1, 1, 1]\n  shininess: 32\n"
         "enable: [lighting, depth_test]\n"
         "draws:\n  - mesh: {sphere: {radius: 1, slices: 16, stacks: 8}}\n" +
         extra;
}

}  // namespace glc::test
