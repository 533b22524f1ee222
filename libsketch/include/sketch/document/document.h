// SPDX-License-Identifier: BSD-3-Clause
// The sketch3d document (.sketch.json, DESIGN.md): meshes, planes and strokes; loading with
// clear errors, atomic saving, and keys from newer writers kept.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sketch/geometry/affine_transform.h"
#include "sketch/geometry/plane.h"
#include "sketch/io/parse_error.h"
#include "sketch/strokes/drawn_stroke.h"

namespace sketch {

inline constexpr int kDocumentVersion = 1;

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
struct Document {
  std::vector<DocumentMesh> meshes;
  std::vector<DocumentPlane> planes;
  std::vector<DrawnStroke> strokes;
  std::shared_ptr<const PreservedJson> preserved;

  int surface_count() const { return static_cast<int>(meshes.size() + planes.size()); }
};

/// Limits that keep a hostile file from exhausting memory.
inline constexpr std::size_t kMaxDocumentBytes = std::size_t{1} << 30;
// kMaxStrokeSamples (sketch/strokes/stroke.h) limits each stroke's samples, as in stroke files.
inline constexpr std::size_t kMaxDocumentItems = 1'000'000;  ///< strokes, meshes, planes, segments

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
