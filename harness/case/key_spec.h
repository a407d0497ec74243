// The case format's vocabulary as data: every key, its type, its range and which GL error a
// value outside that range raises. One table (case_keys.cpp) drives the loader's validation
// (validate.cpp) and generates cases/schema.json (json_schema.cpp), so the two cannot drift.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace glc {

// Accepted numbers: [min, max] (either end exclusive when flagged), plus one isolated value
// (spot_cutoff's 180). gl_error names the error GL raises outside the range, if GL checks it.
struct Range {
  std::optional<double> min;
  std::optional<double> max;
  bool exclusive_min = false;
  std::optional<double> also;
  std::string gl_error;
  bool exclusive_max = false;

  bool contains(double v) const;
  std::string describe() const;  // "in [0, 90] or 180", "> 0", ">= 0"
};

enum class Kind { number, integer, boolean, string, enumeration, vector, list, object, shape };

struct Field;

struct Spec {
  Kind kind = Kind::string;
  std::string doc;                  // one line, for the schema's description (editor hover)
  std::string label;                // the name messages use, when not the key itself
  Range range;                      // number, integer
  std::vector<std::string> values;  // enumeration
  // vector and list: [element]; shape: [the mapping form, the list form]
  std::vector<Spec> element;
  int min_length = 0;                       // vector: fewest numbers; list: fewest items
  int max_length = 0;                       // vector: most numbers; list: 0 = unbounded
  std::vector<Field> fields;                // object
  std::vector<std::string> exactly_one_of;  // object: exactly one of these keys must be given
  bool backend_name = false;     // string: must name a backend (backend.h or glsl:VERT,FRAG)
  bool capability_name = false;  // string: must name a backend capability (expect.require)
};

struct Field {
  std::string name;
  Spec spec;
  bool required = false;
};

// The whole case file.
const Spec& case_spec();

}  // namespace glc
