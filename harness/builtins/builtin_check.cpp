#include "harness/builtins/builtin_check.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "harness/builtins/builtin_deviations.h"
#include "harness/builtins/builtin_expected.h"
#include "harness/builtins/builtin_members.h"

namespace glc {
namespace {

std::int64_t ordered(float f) {
  std::int32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return bits < 0 ? -static_cast<std::int64_t>(bits & 0x7fffffff) : bits;
}

std::string vector_text(const double* v, int n) {
  std::string s = "(";
  char buf[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%.9g", v[i]);
    s += (i ? ", " : "") + std::string(buf);
  }
  return s + ")";
}

// Whether `got` is the expected value within the bound; a bound of 0 asks for the float the GL
// was given, bit for bit.
bool within(const ExpectedMember& e, const glm::dvec4& got, int compared) {
  for (int k = 0; k < compared; ++k) {
    if (!std::isfinite(got[k])) return false;
    if (!(std::abs(got[k] - e.value[k]) <= e.bound[k])) return false;
  }
  return true;
}

glm::dvec4 as_compared(const ExpectedMember& e, const BuiltinTexel& t) {
  glm::dvec4 got(t[0], t[1], t[2], t[3]);
  if (!e.direction) return got;
  const double length = glm::length(glm::dvec3(got));
  return length > 0 ? glm::dvec4(glm::dvec3(got) / length, got.w) : glm::dvec4(NAN);
}

}  // namespace

std::int64_t float_ulps(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return INT64_MAX;
  const std::int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

std::string BuiltinMismatch::text() const {
  const double g[4] = {got[0], got[1], got[2], got[3]};
  const double e[4] = {expected.x, expected.y, expected.z, expected.w};
  const double b[4] = {bound.x, bound.y, bound.z, bound.w};
  return member + " at draw " + std::to_string(draw) + ": got " + vector_text(g, compared) +
         ", the spec's " + vector_text(e, compared) + " within " + vector_text(b, compared) + " (" +
         (ulps == INT64_MAX ? std::string("not a number") : std::to_string(ulps) + " ulp") + "; " +
         derivation + ")" + (deviation.empty() ? "" : " [known: " + deviation + "]");
}

BuiltinCheck check_builtin_state(const Scene& scene, const BuiltinReadback& readback) {
  const std::vector<BuiltinMember>& members = builtin_members();
  BuiltinCheck check;
  check.members = static_cast<int>(members.size());
  check.draws = static_cast<int>(readback.draws.size());
  check.renderer = readback.renderer;
  check.per_member.resize(members.size());
  bool shaped = readback.draws.size() == scene.draws.size();
  for (const auto& row : readback.draws) shaped = shaped && row.size() == members.size();
  if (!shaped) {
    check.shape_error = "the readback holds " + std::to_string(readback.draws.size()) +
                        " rows for the scene's " + std::to_string(scene.draws.size()) +
                        " draws, each expected to hold " + std::to_string(members.size()) +
                        " members";
    return check;
  }
  std::set<std::string> stale;
  for (std::size_t d = 0; d < readback.draws.size() && d < scene.draws.size(); ++d) {
    const Draw& draw = scene.draws[d];
    for (std::size_t i = 0; i < members.size() && i < readback.draws[d].size(); ++i) {
      const BuiltinMember& member = members[i];
      const ExpectedMember e = expected_member(member, draw);
      BuiltinMemberStats& stats = check.per_member[i];
      if (!e.defined) {
        ++check.undefined;
        ++stats.undefined;
        continue;
      }
      ++check.checked;
      ++stats.checked;
      const int compared = std::min(member.components, e.compared);
      const BuiltinTexel& texel = readback.draws[d][i];
      const glm::dvec4 got = as_compared(e, texel);
      const bool ok = within(e, got, compared);
      std::int64_t ulps = 0;
      for (int k = 0; k < compared; ++k)
        ulps =
            std::max(ulps, float_ulps(static_cast<float>(got[k]), static_cast<float>(e.value[k])));
      stats.max_ulps = std::max(stats.max_ulps, ulps);
      if (ok)
        for (int k = 0; k < compared; ++k)
          if (e.bound[k] > 0)
            stats.max_bound_used =
                std::max(stats.max_bound_used, std::abs(got[k] - e.value[k]) / e.bound[k]);
      const std::vector<const BuiltinDeviation*> predicted = predicted_deviations(member, scene, d);
      if (ok) {
        ++check.matched;
        for (const BuiltinDeviation* p : predicted)
          if (!p->sometimes) stale.insert(std::string(p->id));
        continue;
      }
      // The first record that explains the value read: one without a deviant value explains
      // any, one with it only that value.
      const BuiltinDeviation* deviation = nullptr;
      for (const BuiltinDeviation* p : predicted) {
        const std::optional<ExpectedMember> shown =
            p->deviant ? p->deviant(member, scene, d) : std::nullopt;
        if (!shown || within(*shown, as_compared(*shown, texel), compared)) {
          deviation = p;
          break;
        }
      }
      BuiltinMismatch m;
      m.draw = static_cast<int>(d);
      m.member = member.name;
      m.compared = compared;
      m.expected = e.value;
      m.got = texel;
      m.bound = e.bound;
      m.ulps = ulps;
      m.derivation = e.derivation;
      if (deviation) {
        ++stats.known;
        m.deviation = deviation->id;
        check.known.push_back(std::move(m));
      } else {
        ++stats.mismatches;
        check.mismatches.push_back(std::move(m));
      }
    }
  }
  check.stale.assign(stale.begin(), stale.end());
  return check;
}

}  // namespace glc
