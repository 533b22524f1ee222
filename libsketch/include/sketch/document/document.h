// SPDX-License-Identifier: BSD-3-Clause
// The sketch3d document (.sketch.json, docs/annotations.md): meshes, planes and annotations
// (drawn strokes, curves, landmarks, lines, angles) with their categories; loading with clear
// errors, atomic saving, and keys from newer writers kept.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sketch/annotations/annotation.h"
#include "sketch/geometry/affine_transform.h"
#include "sketch/geometry/plane.h"
#include "sketch/io/parse_error.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch {

/// The newest document version this build reads and writes. Version 1 holds meshes, planes and
/// strokes; version 2 adds every other kind of annotation, stable ids, categories and the unit.
inline constexpr int kDocumentVersion = 2;

/// A document that cannot be read or written: the one ParseError of every reader, naming the
/// file, the place in it ("strokes[2].width") and what is wrong.
using DocumentError = ParseError;

struct DocumentMesh {
  /// The mesh file. In memory: as resolved against the document's folder on load (or as the
  /// caller gave it); on disk: relative to the document's folder.
  std::filesystem::path path;
  AffineTransform transform;
  std::string hash;  ///< file_content_hash() of the file when it was added ("" unknown)
  std::shared_ptr<const PreservedJson> preserved;
};

struct DocumentPlane {
  DrawingPlane plane;
  std::shared_ptr<const PreservedJson> preserved;
};

/// Surfaces are numbered meshes first, then planes, in order: a stroke's hits refer to them.
/// Annotations of every kind share one id sequence (AnnotationInfo::id).
struct Document {
  std::vector<DocumentMesh> meshes;
  std::vector<DocumentPlane> planes;
  std::vector<DrawnStroke> strokes;  ///< drawn curves, with their pen samples
  std::vector<SurfaceCurve> curves;  ///< curves without samples (imported, computed, mirrored)
  std::vector<Markup> markups;       ///< landmarks, lines and angles
  std::vector<Category> categories;
  /// The length unit of world coordinates, shown with every measurement ("mm", "um", "m",
  /// "cm", "in", or "" for unitless).
  std::string unit = "mm";
  /// The id the next new annotation gets. Ids below it are in use or retired (never reused).
  int next_id = 1;
  /// The version this document was read from (kDocumentVersion for a new document). A
  /// version-1 document is saved as version 1 until it uses something only version 2 holds.
  int loaded_version = kDocumentVersion;
  std::shared_ptr<const PreservedJson> preserved;

  int surface_count() const { return static_cast<int>(meshes.size() + planes.size()); }
  /// A new id (next_id, which then moves on).
  int take_id() { return next_id++; }
  /// The category of that name, or nullptr.
  const Category* category(const std::string& name) const;
  /// The annotation with that id, of any kind (nullptr when none has it).
  const AnnotationInfo* annotation(int id) const;
  AnnotationInfo* annotation(int id);
  /// Whether an annotation is shown (its category is visible; one without a category always
  /// is) and whether it is locked (its category is locked).
  bool shown(const AnnotationInfo& info) const;
  bool locked(const AnnotationInfo& info) const;
  /// The version save_document writes: 2 when loaded_version is 2 or the document uses what
  /// only version 2 can hold (curves, markups, categories, a unit other than mm, a category,
  /// description or tags on a stroke, a closed stroke, ids other than 1, 2, ... in order).
  int file_version() const;
};

/// Gives every annotation whose id is 0 the next id, in document order (strokes, curves,
/// markups). save_document and document_to_json write ids as if this had run.
void number_annotations(Document& document);

/// Renames the category `from` and moves every annotation of it along. Throws
/// std::invalid_argument when there is no category `from`, or `to` is empty or names another
/// category.
void rename_category(Document& document, const std::string& from, const std::string& to);

/// Limits that keep a hostile file from exhausting memory.
inline constexpr std::size_t kMaxDocumentBytes = std::size_t{1} << 30;
// kMaxStrokeSamples (sketch/strokes/stroke.h) limits each stroke's samples, as in stroke files.
/// Strokes, annotations, meshes, planes, segments, points of a curve or markup.
inline constexpr std::size_t kMaxDocumentItems = 1'000'000;

/// Reads a document. Throws DocumentError naming the file and the offending place
/// ("strokes[2].samples[7][1]: expected a number"): not JSON, truncated, not a sketch3d
/// document, a newer version, wrong types, non-finite numbers, inconsistent counts, limits.
Document load_document(const std::filesystem::path& path);

/// Writes atomically: a temporary file in the same folder, then a rename over `path`.
/// Mesh paths are written relative to `path`'s folder.
void save_document(const Document& document, const std::filesystem::path& path);

/// The JSON text as save_document writes it, for a document that lives in `folder`.
std::string document_to_json(const Document& document, const std::filesystem::path& folder);

/// Parses JSON text; `name` is used in error messages; mesh paths resolve against `folder`.
Document document_from_json(const std::string& text, const std::string& name,
                            const std::filesystem::path& folder);

/// Warnings about the document's meshes: a file that is missing, or whose content hash differs
/// from the recorded one (the mesh changed: attached points may no longer be meaningful).
std::vector<std::string> check_mesh_files(const Document& document);

/// A scene from the document: `meshes[i]` is the loaded mesh of `document.meshes[i]`, placed
/// with its transform; then the planes.
Scene make_scene(const Document& document,
                 const std::vector<std::shared_ptr<const TriangleMesh>>& meshes);

}  // namespace sketch
