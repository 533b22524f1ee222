// SPDX-License-Identifier: BSD-3-Clause
// A small checker for the subset of JSON Schema the tests use: type (string or list), required,
// properties, additionalProperties (false or a schema), items (schema), prefixItems,
// minItems/maxItems, enum, const, minimum/maximum, pattern-free; "$ref" to "#/$defs/NAME";
// anyOf/oneOf. Returns the list of problems, empty when the value conforms.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sketch::testing {

std::vector<std::string> check_schema(const nlohmann::json& value, const nlohmann::json& schema);

}  // namespace sketch::testing
