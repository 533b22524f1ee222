// SPDX-License-Identifier: BSD-3-Clause
// Landmark templates: the ordered list of landmark names that the Landmark tool walks through
// ("3 of 12: nasion"), read from a plain text or JSON file, and the walk over the landmarks
// markup made from it: place the next point, skip it, place one again, reorder.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sketch/annotations/annotation.h"

namespace sketch {

struct LandmarkTemplate {
  std::string name;                ///< the JSON "name", else the file name without extensions
  std::vector<std::string> names;  ///< landmark names, in the order they are placed
  bool operator==(const LandmarkTemplate&) const = default;
};

/// Most landmarks a template may name.
inline constexpr std::size_t kMaxTemplateLandmarks = 10000;

/// Reads a template from text. Plain text: one name per line; surrounding blanks are trimmed,
/// and empty lines and lines starting with '#' are skipped. JSON (the text starts with '[' or
/// '{'): an array of names, or an object {"name": ..., "landmarks": [...]} whose landmarks are
/// names or objects with a "name". Throws ParseError naming `file` and the line or JSON place:
/// no names, an empty name, a name twice, a name of more than 256 bytes, more than
/// kMaxTemplateLandmarks names.
LandmarkTemplate landmark_template_from_text(const std::string& text, const std::string& file);
/// Reads the file; its name (without ".json"/".txt") names the template unless the JSON does.
LandmarkTemplate load_landmark_template(const std::filesystem::path& path);

/// A landmarks markup with one point per name, none placed yet; labelled with the template's
/// name.
Markup template_markup(const LandmarkTemplate& tmpl);

/// Where the Landmark tool is in a landmarks markup: the point it places next. That is the first
/// point still to place (no position, not skipped), unless redo() chose one; so after an undo
/// that gives back an earlier state of the markup, the walk follows by itself.
class TemplateWalk {
 public:
  /// The index of the point placed next, or nullopt when every point is placed or skipped.
  std::optional<std::size_t> current(const Markup& markup) const;
  /// "3 of 12: nasion"; when done, "12 landmarks: 10 placed, 2 skipped".
  std::string prompt(const Markup& markup) const;
  /// Places the current point at `hit` (clearing its skip) and moves on. False when done.
  bool place(Markup& markup, const SurfaceHit& hit);
  /// Marks the current point skipped (it keeps no position) and moves on. False when done.
  bool skip(Markup& markup);
  /// Makes point `index` the next one to place: its position and skip are cleared.
  void redo(Markup& markup, std::size_t index);

 private:
  std::optional<std::size_t> chosen_;  ///< redo()'s point, until it is placed or skipped
};

/// Moves point `from` to position `to` (the others keep their order). Throws
/// std::out_of_range for an index past the end.
void move_point(Markup& markup, std::size_t from, std::size_t to);

}  // namespace sketch
