// SPDX-License-Identifier: GPL-3.0-or-later
#include "region_files.h"

#include <QObject>

#include "region_actors.h"
#include "session.h"
#include "sketch/annotations/region_export.h"

namespace sketch::gui {

bool export_region_of(const Session& session, int id, const QString& path, QString* message) {
  const Document& doc = session.document();
  // Hidden categories too: the user chose this one.
  for (const RegionSource& src : region_sources(doc, session.scene(), true)) {
    if (src.id != id) continue;
    try {
      const Region region = cut_region(session.scene(), *src.path, src.side);
      export_region(region.cut, {id, true}, path.toStdString());
      std::size_t inside = 0;
      for (const std::uint8_t in : region.cut.inside)
        inside += in != 0;
      *message = QObject::tr("Region of #%1: area %2 %3², %4 faces written to %5")
                     .arg(id)
                     .arg(region.area, 0, 'g', 6)
                     .arg(QString::fromStdString(doc.unit))
                     .arg(inside)
                     .arg(path);
      return true;
    } catch (const std::exception& e) {  // RegionError, a bad ending, a file not written
      *message = QObject::tr("No region for #%1: %2").arg(id).arg(e.what());
      return false;
    }
  }
  *message = QObject::tr("#%1 is not a closed curve on a mesh").arg(id);
  return false;
}

}  // namespace sketch::gui
