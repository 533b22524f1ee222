// SPDX-License-Identifier: BSD-3-Clause
// Exchange with other tools (docs/interop.md): 3D Slicer markups (.mrk.json) and MeshLab
// PickPoints (.pp) read onto the document's meshes, PickPoints and W3C Web Annotation
// (.wadm.jsonld) written. write_markups (sketch/document/exports.h) writes the Slicer side.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sketch/document/document.h"
#include "sketch/document/exports.h"
#include "sketch/geometry/vec.h"
#include "sketch/strokes/scene.h"

namespace sketch {

struct ImportOptions {
  /// Farthest (world units) an imported point may be from the nearest mesh to be bound to it.
  /// A farther point is flagged: it keeps the file's position, unbound (surface kViewPlane),
  /// and the report lists it. nullopt: 1% of the diagonal of the scene's meshes' bounds.
  std::optional<double> max_distance;
  /// The coordinate system our world coordinates are in, as ExportOptions's
  /// markups_coordinate_system declares it on export ("LPS" or "RAS"). A Slicer file in the
  /// other system has x and y negated on import.
  std::string world_coordinate_system = "LPS";
  /// Join consecutive snapped points of an imported curve by walking the mesh between them
  /// (walk_between); off, or where a walk fails, the snapped points are joined straight.
  bool walk_curves = true;
};

/// One defined point of the file, as it was imported.
struct ImportedPoint {
  int annotation = 0;     ///< the id its annotation got
  std::string label;      ///< its annotation's label
  std::size_t index = 0;  ///< its control point's index in the file's markup (or .pp point)
  std::string name;       ///< the control point's name ("" for curve points)
  Vec3d position;         ///< the file's position, in our world coordinates
  /// Distance from the file's position to where it was bound. nullopt when it was not snapped:
  /// a binding read back from our own export, or no mesh to snap to.
  std::optional<double> residual;
  bool flagged = false;       ///< farther than max_distance: kept at `position`, unbound
  bool kept_binding = false;  ///< our own export of the same mesh: its binding read back
};

/// What an import did. Residual statistics are over the snapped points (flagged included).
struct ImportReport {
  std::string file;
  std::vector<int> ids;  ///< the imported annotations' ids, in file order
  std::vector<ImportedPoint> points;
  std::size_t undefined = 0;       ///< control points without a position (skipped template points)
  std::size_t snapped = 0;         ///< points snapped to a mesh (flagged ones included)
  std::size_t flagged = 0;         ///< of them, farther than max_distance
  std::size_t kept = 0;            ///< bindings read back from our own export
  double max_residual = 0;         ///< 0 when nothing was snapped
  double median_residual = 0;      ///< of an even count, the mean of the middle two
  double max_distance = 0;         ///< the limit used
  std::vector<std::string> notes;  ///< what was skipped or approximated, in the user's words

  /// "3 annotations, 12 points: 10 snapped (max residual 0.0012, median 0.0003), 2 flagged
  /// farther than 0.5, 0 read back" and the flagged points and notes, one a line.
  std::string summary() const;
};

/// Reads a 3D Slicer markups file (Fiducial, Line, Angle, Curve, ClosedCurve; LPS or RAS;
/// Plane and ROI are skipped with a note) onto the document's meshes and appends its
/// annotations. `scene` is the document's (make_scene). Points are snapped with Scene::snap and
/// curves walked; our own export (its "sketch3d" extension) reads back losslessly: ids, labels,
/// categories, tags, and the bindings when the mesh's hash matches. Ids: a file's id is kept
/// when the document never used it (it is at least document.next_id) and it is unique in the
/// file; otherwise the annotation gets a new id (Document::take_id). Throws ParseError naming
/// the file and the place ("markups[2].controlPoints[5].position: expected 3 numbers"); the
/// document is unchanged when anything fails.
ImportReport import_markups(Document& document, const Scene& scene, const std::string& path,
                            const ImportOptions& options = {});
/// The same from the file's text; `name` is the file named in errors and the report.
ImportReport import_markups_text(Document& document, const Scene& scene, const std::string& text,
                                 const std::string& name, const ImportOptions& options = {});

/// Reads a MeshLab PickPoints file (<PickedPoints><point x y z active name/>...) as one
/// landmarks annotation (labelled after the file), snapped like import_markups. An inactive
/// point (active="0") becomes a skipped (undefined) control point. Throws ParseError naming
/// the file and line; the document is unchanged when anything fails.
ImportReport import_pickpoints(Document& document, const Scene& scene, const std::string& path,
                               const ImportOptions& options = {});
ImportReport import_pickpoints_text(Document& document, const Scene& scene, const std::string& text,
                                    const std::string& name, const ImportOptions& options = {});

/// import_markups or import_pickpoints by the file's ending (.pp, else Slicer JSON).
ImportReport import_annotations(Document& document, const Scene& scene, const std::string& path,
                                const ImportOptions& options = {});

/// MeshLab PickPoints: the landmarks only, one <point> per control point in id order (a
/// skipped point is written at 0 0 0 with active="0"), named "LABEL:NAME" when the document
/// has more than one landmarks annotation, else NAME. DataFileName is the first mesh's file.
void write_pickpoints(const Document& document, std::ostream& out,
                      const ExportOptions& options = {});

/// W3C Web Annotation (JSON-LD): an AnnotationCollection whose one AnnotationPage holds one
/// Annotation per annotation, in id order: TextualBody bodies (label "identifying",
/// description "describing", category "classifying", each tag "tagging") and a target whose
/// source is the scan (file name and content hash) and whose selector is a custom
/// "sketch3d:PointSelector" with the points, their names, the unit and coordinate system
/// (docs/interop.md: the model has no 3D selector).
void write_web_annotations(const Document& document, std::ostream& out,
                           const ExportOptions& options = {});

}  // namespace sketch
