#include "harness/report/feature_labels.h"

namespace glc {
namespace {

std::string light_list(std::uint8_t bits) {
  std::string out;
  for (int i = 0; i < kMaxLights; ++i)
    if (bits & (1u << i)) out += (out.empty() ? "" : ",") + std::to_string(i);
  return out;
}

struct Flag {
  bool Features::*member;
  const char* label;  // name and the OpenGL 2.1 section that specifies it
};

constexpr Flag kFlags[] = {
    {&Features::local_viewer, "local-viewer 2.14.1"},
    {&Features::two_side, "two-side 2.14.1"},
    {&Features::separate_specular, "separate-specular 2.14.1"},
    {&Features::color_material, "color-material 2.14.3"},
    {&Features::normalize, "normalize 2.11.3"},
    {&Features::rescale_normal, "rescale-normal 2.11.3"},
    {&Features::reflection_specular, "reflection-specular (not GL)"},
    {&Features::flat, "flat 2.14.7"},
    {&Features::cull_face, "cull-face 3.5.1"},
    {&Features::depth_test, "depth-test 4.1.6"},
};

}  // namespace

std::vector<std::string> feature_labels(const Features& f) {
  std::vector<std::string> out;
  if (f.lighting) {
    out.push_back("lighting 2.14.1");
    if (f.enabled_lights) out.push_back("lights " + light_list(f.enabled_lights));
    if (f.positional_lights) out.push_back("positional " + light_list(f.positional_lights));
    if (f.spot_lights) out.push_back("spot 2.14.1");
    if (f.attenuated_lights) out.push_back("attenuation 2.14.1");
  } else {
    out.push_back("unlit 2.14");
  }
  for (const Flag& flag : kFlags)
    if (f.*flag.member) out.push_back(flag.label);
  return out;
}

}  // namespace glc
