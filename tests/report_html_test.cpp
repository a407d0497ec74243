#include <catch2/catch.hpp>
#include <set>

#include "harness/image/png_io.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

constexpr const char* kChromium = "/usr/bin/chromium";

std::string chromium(const fs::path& dir, const std::string& arguments) {
  const std::string command =
      std::string(kChromium) + " --headless --no-sandbox --disable-gpu --user-data-dir='" +
      (dir / "chromium-profile").string() + "' " + arguments + " 2>/dev/null";
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  ::pclose(pipe);
  return out;
}

TEST_CASE("report.html renders in headless Chromium without script errors or broken images") {
  if (!fs::exists(kChromium)) {
    WARN("chromium is not installed: the HTML report was not checked in a browser");
    return;
  }
  const fs::path dir = fresh_dir("report_html");
  write_text(dir / "cases/demo/pass.yaml",
             sphere_case("expect:\n  compare:\n    - {expected: reference, actual: "
                         "reference-float}\n"));
  const std::string phong_fails = sphere_case(
      "expect:\n  compare:\n    - {expected: reference, actual: reference-phong, threshold: 0, "
      "edge: 0}\n");
  write_text(dir / "cases/demo/fail.yaml", phong_fails);
  // A name with every character a link can break on: its images must load too. It fails like
  // demo/fail and sorts before it, so its row is at the top of the page, where lazy images load.
  write_text(dir / "cases/demo/a#b%41 c \xC3\xA9?.yaml", phong_fails);
  const std::string cases = (dir / "cases").string();
  const CommandResult run = run_glconform("run '" + cases + "' --cases-root '" + cases +
                                          "' --out '" + (dir / "report").string() + "'");
  INFO(run.output);
  REQUIRE(run.exit_code == 1);  // the Phong comparison fails, by construction
  const std::string url = "file://" + (dir / "report/report.html").string();

  const std::string dom = chromium(dir, "--virtual-time-budget=3000 --dump-dom '" + url + "'");
  REQUIRE_FALSE(dom.empty());
  CHECK_THAT(dom, Catch::Contains("data-report=\"ready\""));
  CHECK_THAT(dom, Catch::Contains("data-broken-images=\"0\""));
  CHECK_THAT(dom, Catch::Contains("src=\"images/demo/a%23b%2541%20c%20%C3%A9%3F/reference.png\""));
  CHECK(dom.find("demo/fail") < dom.find("demo/pass", dom.find("<section")));

  const fs::path shot = dir / "screenshot.png";
  chromium(dir, "--screenshot='" + shot.string() + "' --window-size=1400,1000 '" + url + "'");
  REQUIRE(fs::exists(shot));
  const Image image = read_png(shot.string());
  CHECK(image.width == 1400);
  CHECK(image.height == 1000);
  std::set<std::uint32_t> colours;
  bool fail_banner = false;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
      fail_banner |= p[0] == 0xfd && p[1] == 0xe7 && p[2] == 0xe7;  // .banner.bad
    }
  CHECK(colours.size() > 50);  // text, tables and lit spheres, not a blank page
  CHECK(fail_banner);
}

}  // namespace
}  // namespace glc::test
