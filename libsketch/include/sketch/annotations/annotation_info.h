// SPDX-License-Identifier: BSD-3-Clause
// The identity and meaning every annotation carries, whatever its kind.
#pragma once

#include <string>
#include <vector>

namespace sketch {

/// Identity and meaning, shared by every kind of annotation.
struct AnnotationInfo {
  /// Positive and unique in its document; never reused, not even after a delete, so commands,
  /// exports and the CLI can name an annotation by it. 0 until the document numbers it.
  int id = 0;
  std::string label;
  std::string category;  ///< the name of one of the document's categories, or ""
  std::string description;
  std::vector<std::string> tags;
  bool operator==(const AnnotationInfo&) const = default;
};

}  // namespace sketch
