// SPDX-License-Identifier: GPL-3.0-or-later
// The open document and everything derived from it that the app needs: the loaded scans with
// their BVHs, the scene of drawing surfaces, the active plane and the settings for new strokes.
// Every change to the document goes through the undo stack (see document_commands.h).
#pragma once

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <optional>
#include <vector>

#include "scan_loading.h"
#include "sketch/document/document.h"
#include "sketch/strokes/scene.h"
#include "sketch/strokes/stroke.h"

namespace sketch::gui {

/// What importing annotations changes in a document: its curves, markups, categories, next id
/// and unit (an import adds no strokes, meshes or planes).
struct ImportedParts {
  std::vector<SurfaceCurve> curves;
  std::vector<Markup> markups;
  std::vector<Category> categories;
  int next_id = 1;
  std::string unit;
};

class Session : public QObject {
  Q_OBJECT
 public:
  explicit Session(QObject* parent = nullptr);

  const Document& document() const { return document_; }
  const Scene& scene() const { return scene_; }
  const std::vector<LoadedScan>& scans() const { return scans_; }
  QUndoStack* undo_stack() { return &undo_; }

  /// Where Ctrl+S saves; empty for a document never saved.
  const QString& path() const { return path_; }
  bool modified() const { return !undo_.isClean(); }
  WorldBounds bounds() const;

  /// Replaces everything (New, Open): clears the undo history.
  void reset(Document document, std::vector<LoadedScan> scans, const QString& path);
  /// Writes the document to `path` atomically and makes it the document's path.
  void save(const QString& path);

  // Settings for new strokes (not part of the undo history).
  StrokeSettings settings;
  Color color;
  int active_plane = 0;  ///< index into document().planes

  /// Scene surface index of the active plane, or -1 (plane_surface in
  /// sketch/strokes/active_plane.h).
  int active_plane_surface() const;
  /// Index of the stroke whose curve passes nearest display point (x, y) within `radius_px`
  /// in the current view, or nullopt (stroke_under_pointer in sketch/strokes/curve_picking.h).
  std::optional<std::size_t> stroke_at(const Camera& view, double x, double y,
                                       double radius_px) const;

  // Direct mutators used by the undo commands only; they emit changed().
  void insert_stroke(std::size_t index, DrawnStroke stroke);
  DrawnStroke remove_stroke(std::size_t index);
  void replace_stroke(std::size_t index, DrawnStroke stroke);
  /// The id the next new annotation gets (commands set it back on undo, so that undoing an
  /// addition gives back the document as it was).
  void set_next_id(int next_id) { document_.next_id = next_id; }
  /// The markup with that id: its index in document().markups, or nullopt.
  std::optional<std::size_t> markup_index(int id) const;
  /// Replaces the markup with `markup`'s id, or adds it (in id order); nullopt removes the
  /// markup `id`.
  void put_markup(int id, std::optional<Markup> markup);
  /// Replaces the curve with that id (nothing when none has it).
  void replace_curve(int id, SurfaceCurve curve);
  /// Replaces the label, category, description and tags of annotation `id` (of any kind).
  void set_info(int id, const AnnotationInfo& info);
  void set_categories(std::vector<Category> categories);
  /// rename_category() of sketch/document/document.h (throws std::invalid_argument as it does).
  void rename_category(const std::string& from, const std::string& to);
  void set_unit(std::string unit);
  ImportedParts imported_parts() const;
  void set_imported_parts(ImportedParts parts);
  void set_planes(std::vector<DocumentPlane> planes);
  void add_scan(LoadedScan scan, DocumentMesh mesh);
  void remove_last_scan();

 signals:
  /// Any annotation changed: strokes, curves, markups, categories or the unit.
  void strokes_changed();
  void planes_changed();
  void meshes_changed();

 private:
  void rebuild_scene();

  Document document_;
  std::vector<LoadedScan> scans_;
  Scene scene_;
  QString path_;
  QUndoStack undo_;
};

}  // namespace sketch::gui
