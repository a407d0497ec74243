#include "harness/case/json_schema.h"

#include "harness/case/key_spec.h"
#include "harness/text/json.h"
#include "scene/backend_names.h"

namespace glc {
namespace {

Json schema_of(const Spec& spec, const BackendVocabulary& backends);

Json with_description(Json j, const Spec& spec) {
  if (!spec.doc.empty()) j.set("description", Json::string(spec.doc));
  return j;
}

Json strings(const std::vector<std::string>& values) {
  Json list = Json::array();
  for (const std::string& v : values) list.push(Json::string(v));
  return list;
}

Json range_schema(const char* type, const Range& r) {
  Json j = Json::object();
  j.set("type", Json::string(type));
  if (r.min) j.set(r.exclusive_min ? "exclusiveMinimum" : "minimum", Json::number(*r.min));
  if (r.max) j.set(r.exclusive_max ? "exclusiveMaximum" : "maximum", Json::number(*r.max));
  return j;
}

Json number_schema(const Spec& spec) {
  const char* type = spec.kind == Kind::integer ? "integer" : "number";
  if (!spec.range.also) return with_description(range_schema(type, spec.range), spec);
  Json isolated = Json::object();
  isolated.set("const", Json::number(*spec.range.also));
  Json j = Json::object();
  j.set("anyOf", Json::array().push(range_schema(type, spec.range)).push(std::move(isolated)));
  return with_description(std::move(j), spec);
}

Json string_schema(const Spec& spec, const BackendVocabulary& backends) {
  Json j = Json::object();
  j.set("type", Json::string("string"));
  if (spec.capability_name) j.set("enum", strings(backends.capabilities));
  if (spec.backend_name) {
    Json named = Json::object();
    named.set("enum", strings(backends.names));
    Json shader_pair = Json::object();
    shader_pair.set("pattern", Json::string("^glsl:[^,]+,[^,]+$"));
    j.set("anyOf", Json::array().push(std::move(named)).push(std::move(shader_pair)));
  }
  return with_description(std::move(j), spec);
}

Json array_schema(const Spec& spec, const BackendVocabulary& backends) {
  Json j = Json::object();
  j.set("type", Json::string("array"));
  j.set("items", schema_of(spec.element.front(), backends));
  if (spec.min_length > 0) j.set("minItems", Json::number(spec.min_length));
  if (spec.kind == Kind::vector) j.set("maxItems", Json::number(spec.max_length));
  return with_description(std::move(j), spec);
}

Json object_schema(const Spec& spec, const BackendVocabulary& backends) {
  Json properties = Json::object();
  std::vector<std::string> required;
  for (const Field& f : spec.fields) {
    properties.set(f.name, schema_of(f.spec, backends));
    if (f.required) required.push_back(f.name);
  }
  Json j = Json::object();
  j.set("type", Json::string("object"));
  j.set("properties", std::move(properties));
  j.set("additionalProperties", Json::boolean(false));
  if (!required.empty()) j.set("required", strings(required));
  if (!spec.exactly_one_of.empty()) {
    Json alternatives = Json::array();
    for (const std::string& key : spec.exactly_one_of) {
      Json one = Json::object();
      one.set("required", strings({key}));
      alternatives.push(std::move(one));
    }
    j.set("oneOf", std::move(alternatives));
  }
  return with_description(std::move(j), spec);
}

Json schema_of(const Spec& spec, const BackendVocabulary& backends) {
  switch (spec.kind) {
    case Kind::number:
    case Kind::integer:
      return number_schema(spec);
    case Kind::boolean: {
      Json j = Json::object();
      j.set("type", Json::string("boolean"));
      return with_description(std::move(j), spec);
    }
    case Kind::string:
      return string_schema(spec, backends);
    case Kind::enumeration: {
      Json j = Json::object();
      j.set("enum", strings(spec.values));
      return with_description(std::move(j), spec);
    }
    case Kind::vector:
    case Kind::list:
      return array_schema(spec, backends);
    case Kind::object:
      return object_schema(spec, backends);
    case Kind::shape: {
      Json j = Json::object();
      j.set("oneOf", Json::array()
                         .push(schema_of(spec.element[0], backends))
                         .push(schema_of(spec.element[1], backends)));
      return with_description(std::move(j), spec);
    }
  }
  return Json::object();
}

}  // namespace

std::string case_json_schema(const BackendVocabulary& backends) {
  Json root = Json::object();
  root.set("$schema", Json::string("http://json-schema.org/draft-07/schema#"));
  root.set("title", Json::string("glconform case"));
  const Json spec = schema_of(case_spec(), backends);
  for (const auto& [key, value] : spec.members()) root.set(key, value);
  return root.dump() + "\n";
}

}  // namespace glc
