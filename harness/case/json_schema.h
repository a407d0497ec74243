// cases/schema.json, generated from the key table (key_spec.h) so the schema editors use and the
// loader's own checks cannot drift apart. JSON Schema draft-07, the dialect YAML language servers
// read. tests/schema_test.cpp checks the committed file against this text.
#pragma once

#include <string>

#include "scene/backend_names.h"

namespace glc {

// The exact text of cases/schema.json; backend names are those of `backends` (the catalog's).
std::string case_json_schema(const BackendVocabulary& backends);

}  // namespace glc
