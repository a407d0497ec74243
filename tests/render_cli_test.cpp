// `glconform render` exit codes (docs/architecture.md "Command line"): 0 and the PNG written; 2 bad
// input with the loader's FILE:LINE:COL message and nothing written; 3 not supported with the
// reason; 1 any other failure with its message.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

namespace {

namespace fs = std::filesystem;

struct Run {
  int exit_code;
  std::string err;
};

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("glc-render-cli-" + std::to_string(getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  std::string path(const std::string& name) const { return (dir / name).string(); }

  Run render(const std::string& args) const {
    const std::string err = path("stderr.txt");
    const int status = std::system(
        (std::string(GLC_PROGRAM) + " render " + args + " >/dev/null 2>" + err).c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
  }
};

const char* kQuad =
    "size: [16, 16]\nenable: [lighting]\nlights: [{index: 0}]\n"
    "draws:\n  - mesh: {grid: {n: 1, size: 2}}\n";

TEST_CASE("render exits 0 and writes the PNG for every Mesa backend") {
  const Scratch s;
  const std::string c = s.write("quad.yaml", kQuad);
  for (const char* backend :
       {"osmesa", "osmesa-softpipe", "egl", "glsl-gouraud", "glsl-phong", "glsl-phong-builtins"}) {
    const std::string out = s.path(std::string(backend) + ".png");
    const Run r = s.render(c + " --backend " + backend + " -o " + out);
    INFO(backend << ": " << r.err);
    CHECK(r.exit_code == 0);
    CHECK(fs::file_size(out) > 0);
  }
}

TEST_CASE("render exits 2 for a bad case or bad options and writes nothing") {
  const Scratch s;
  const std::string bad = s.write("bad.yaml", "lights:\n  - index: 0\n    spot_cutoff: 120\n");
  const std::string out = s.path("out.png");
  Run r = s.render(bad + " --backend osmesa -o " + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err ==
        bad + ":3:18: spot_cutoff must be in [0, 90] or 180, got 120 (GL_INVALID_VALUE)\n");
  const std::string good = s.write("quad.yaml", kQuad);
  r = s.render(good + " --backend nosuch -o " + out);
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("unknown backend 'nosuch'") != std::string::npos);
  for (const char* timeout : {"-1", "nan", "inf", "1e308"}) {
    INFO("--timeout " << timeout);
    r = s.render(good + " --backend osmesa -o " + out + " --timeout " + timeout);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--timeout must be a number of seconds in (0, 3600], got '" +
                     std::string(timeout) + "'") != std::string::npos);
  }
  r = s.render(good + " --backend osmesa");
  CHECK(r.exit_code == 2);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("render exits 3 when the backend cannot express the case and 1 on a compile error") {
  const Scratch s;
  const std::string reflection =
      s.write("reflection.yaml", std::string(kQuad) + "specular_model: reflection\n");
  const std::string out = s.path("out.png");
  Run r = s.render(reflection + " --backend osmesa -o " + out);
  INFO(r.err);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("osmesa: not_supported: ") == 0);
  CHECK_FALSE(fs::exists(out));

  const std::string quad = s.write("quad.yaml", kQuad);
  const std::string vert =
      s.write("v.vert", "#version 120\nvoid main() { gl_Position = ftransform(); }\n");
  const std::string frag = s.write("f.frag", "#version 120\nvoid main() { nope; }\n");
  r = s.render(quad + " --backend glsl:" + vert + "," + frag + " -o " + out);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("compile_error: " + frag + ": compile failed") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

}  // namespace

TEST_CASE("render refuses a FIFO, a device, a folder and an oversized file as the case") {
  // Each once hung, ran out of memory or said "got nothing" (issue 14, defect 4).
  const Scratch s;
  const std::string out = s.path("out.png");
  const std::string fifo = s.path("pipe.yaml");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const std::string big = s.write("big.yaml", "# " + std::string(5 << 20, 'x') + "\n");
  const std::pair<std::string, std::string> expected[] = {
      {fifo, fifo + ":1:1: not a regular file (a device or FIFO); a case is a YAML file"},
      {"/dev/zero", "/dev/zero:1:1: not a regular file (a device or FIFO); a case is a YAML file"},
      {s.dir.string(),
       s.dir.string() + ":1:1: not a regular file (a directory); a case is a YAML file"},
      {big, big + ":1:1: the file is 5242883 bytes; a case may have at most 4194304 (4 MiB)"}};
  for (const auto& [file, message] : expected) {
    INFO(file);
    const Run r = s.render(file + " --backend reference -o " + out);
    CHECK(r.exit_code == 2);
    CHECK(r.err == message + "\n");
    CHECK_FALSE(fs::exists(out));
  }
}
