// Typed members of the JSON objects of one file read with yaml-cpp (JSON is YAML 1.2), each
// error a CaseError at the offending value's FILE:LINE:COL, or the object's for a member that
// is missing, saying what was expected. A string is a quoted scalar and a number a plain one,
// so "2" is not taken for 2.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace glc {

class JsonFields {
 public:
  explicit JsonFields(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;

  // The member `key` of `object`; `expected` says what it should hold when it is missing.
  YAML::Node member(const YAML::Node& object, const char* key, const char* expected) const;

  std::string text(const YAML::Node& object, const char* key) const;
  std::string text_or_empty(const YAML::Node& object, const char* key) const;  // null: ""
  double number(const YAML::Node& object, const char* key) const;
  double number_or_infinity(const YAML::Node& object, const char* key) const;  // null: inf
  long long whole(const YAML::Node& object, const char* key) const;
  int integer(const YAML::Node& object, const char* key) const;
  bool boolean(const YAML::Node& object, const char* key) const;
  YAML::Node list(const YAML::Node& object, const char* key) const;
  std::vector<std::string> texts(const YAML::Node& object, const char* key) const;

  // `v` as a list of `size` (or `other`) whole numbers in [low, high]; `what` names it.
  std::vector<int> integers(const YAML::Node& v, const std::string& what, std::size_t size,
                            std::size_t other, int low, int high) const;

 private:
  double number_value(const YAML::Node& v, const std::string& what) const;
  long long whole_value(const YAML::Node& v, const std::string& what) const;

  const std::string& path_;
};

}  // namespace glc
