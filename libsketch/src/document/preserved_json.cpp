// SPDX-License-Identifier: BSD-3-Clause
#include "preserved_json.h"

namespace sketch {
namespace {

void merge_into(nlohmann::json& base, nlohmann::json&& current) {
  if (!base.is_object() || !current.is_object()) {
    base = std::move(current);
    return;
  }
  for (auto it = current.begin(); it != current.end(); ++it) {
    auto found = base.find(it.key());
    if (found == base.end())
      base[it.key()] = std::move(it.value());
    else
      merge_into(*found, std::move(it.value()));
  }
}

}  // namespace

nlohmann::json merged(const std::shared_ptr<const PreservedJson>& original,
                      nlohmann::json current) {
  if (!original || !original->value.is_object()) return current;
  nlohmann::json base = original->value;
  merge_into(base, std::move(current));
  return base;
}

std::shared_ptr<const PreservedJson> preserve(const nlohmann::json& value) {
  return std::make_shared<const PreservedJson>(PreservedJson{value});
}

}  // namespace sketch
