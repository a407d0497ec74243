// A minimal JSON value and writer, the one every generated JSON file goes through (the case
// schema, the suite's results.json): ordered members, two-space indentation, numbers as short as
// they read, so generated files are stable and diff well.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace glc {

class Json {
 public:
  static Json object();
  static Json array();
  static Json string(std::string s);
  static Json number(double v);  // null when not finite (JSON has no NaN or infinity)
  static Json boolean(bool b);
  static Json null();

  Json& set(const std::string& key, Json value);  // object: append a member
  Json& push(Json value);                         // array: append an item
  const std::vector<std::pair<std::string, Json>>& members() const { return members_; }

  std::string dump(int indent = 0) const;

 private:
  enum class Type { object, array, string, number, boolean, null } type_ = Type::object;
  std::vector<std::pair<std::string, Json>> members_;
  std::vector<Json> items_;
  std::string text_;  // string contents, or the number / boolean as written
};

}  // namespace glc
