// SPDX-License-Identifier: BSD-3-Clause
// Private to libsketch: the JSON objects of a loaded document, kept to merge into on save so
// that keys this version does not know survive.
#pragma once

#include <nlohmann/json.hpp>

#include "sketch/strokes/drawn_stroke.h"

namespace sketch {

struct PreservedJson {
  nlohmann::json value;
};

/// `current` written over `original`: objects merge key by key (recursively), anything else
/// is replaced by the current value.
nlohmann::json merged(const std::shared_ptr<const PreservedJson>& original, nlohmann::json current);

std::shared_ptr<const PreservedJson> preserve(const nlohmann::json& value);

}  // namespace sketch
