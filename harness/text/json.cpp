#include "harness/text/json.h"

#include <cmath>

#include "harness/text/escape.h"
#include "harness/text/numbers.h"

namespace glc {

Json Json::object() {
  return Json{};
}

Json Json::array() {
  Json j;
  j.type_ = Type::array;
  return j;
}

Json Json::string(std::string s) {
  Json j;
  j.type_ = Type::string;
  j.text_ = std::move(s);
  return j;
}

Json Json::number(double v) {
  if (!std::isfinite(v)) return null();
  Json j;
  j.type_ = Type::number;
  j.text_ = format_number(v);
  return j;
}

Json Json::boolean(bool b) {
  Json j;
  j.type_ = Type::boolean;
  j.text_ = b ? "true" : "false";
  return j;
}

Json Json::null() {
  Json j;
  j.type_ = Type::null;
  j.text_ = "null";
  return j;
}

Json& Json::set(const std::string& key, Json value) {
  members_.emplace_back(key, std::move(value));
  return *this;
}

Json& Json::push(Json value) {
  items_.push_back(std::move(value));
  return *this;
}

std::string Json::dump(int indent) const {
  const std::string inner(indent + 2, ' ');
  const std::string outer(indent, ' ');
  switch (type_) {
    case Type::string:
      return json_string(text_);
    case Type::number:
    case Type::boolean:
    case Type::null:
      return text_;
    case Type::array: {
      if (items_.empty()) return "[]";
      std::string out = "[\n";
      for (std::size_t i = 0; i < items_.size(); ++i)
        out += inner + items_[i].dump(indent + 2) + (i + 1 < items_.size() ? ",\n" : "\n");
      return out + outer + "]";
    }
    case Type::object: {
      if (members_.empty()) return "{}";
      std::string out = "{\n";
      for (std::size_t i = 0; i < members_.size(); ++i)
        out += inner + json_string(members_[i].first) + ": " + members_[i].second.dump(indent + 2) +
               (i + 1 < members_.size() ? ",\n" : "\n");
      return out + outer + "}";
    }
  }
  return "";
}

}  // namespace glc
