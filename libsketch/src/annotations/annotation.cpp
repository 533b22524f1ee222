// SPDX-License-Identifier: BSD-3-Clause
// The names of the markup kinds.
#include "sketch/annotations/annotation.h"

#include <stdexcept>

namespace sketch {

const char* markup_kind_name(MarkupKind kind) {
  switch (kind) {
    case MarkupKind::landmarks:
      return "landmarks";
    case MarkupKind::line:
      return "line";
    case MarkupKind::angle:
      return "angle";
  }
  return "landmarks";
}

MarkupKind parse_markup_kind(const std::string& name) {
  for (MarkupKind k : {MarkupKind::landmarks, MarkupKind::line, MarkupKind::angle})
    if (name == markup_kind_name(k)) return k;
  throw std::invalid_argument("unknown markup kind \"" + name +
                              "\" (known: landmarks, line, angle)");
}

}  // namespace sketch
