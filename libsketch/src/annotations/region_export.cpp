// SPDX-License-Identifier: BSD-3-Clause
// The cut mesh of a region in VTK XML PolyData, binary PLY and OBJ.
#include "sketch/annotations/region_export.h"

#include <algorithm>
#include <bit>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "document/atomic_file.h"
#include "document/export_support.h"

namespace sketch {
namespace {

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

/// The faces to write and, for each point used, its new index.
struct Selection {
  std::vector<std::size_t> faces;
  std::vector<std::uint32_t> point_index;  ///< old index -> new, or kUnused
  std::vector<std::size_t> points;         ///< new index -> old
  static constexpr std::uint32_t kUnused = 0xffffffffu;
};

int region_value(const CutMesh& cut, const RegionExport& what, std::size_t face) {
  if (!what.regions.empty()) return what.regions[face];
  return cut.inside[face] ? what.id : 0;
}

Selection select(const CutMesh& cut, const RegionExport& what) {
  Selection s;
  s.point_index.assign(cut.points.size(), Selection::kUnused);
  for (std::size_t f = 0; f < cut.triangles.size(); ++f) {
    if (what.inside_only && !region_value(cut, what, f)) continue;
    s.faces.push_back(f);
    for (std::uint32_t v : cut.triangles[f])
      if (s.point_index[v] == Selection::kUnused) {
        s.point_index[v] = static_cast<std::uint32_t>(s.points.size());
        s.points.push_back(v);
      }
  }
  return s;
}

template <typename T>
void put(std::ostream& out, T value) {
  static_assert(std::endian::native == std::endian::little, "PLY output assumes little endian");
  out.write(reinterpret_cast<const char*>(&value), sizeof value);
}

}  // namespace

RegionFormat region_format_of(const std::string& path) {
  if (ends_with(path, ".vtp")) return RegionFormat::vtp;
  if (ends_with(path, ".ply")) return RegionFormat::ply;
  if (ends_with(path, ".obj")) return RegionFormat::obj;
  throw std::invalid_argument("cannot tell the region format of '" + path +
                              "': name it .vtp, .ply or .obj");
}

void write_region_vtp(const CutMesh& cut, const RegionExport& what, std::ostream& out) {
  const Selection s = select(cut, what);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
         "  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << s.points.size() << "\" NumberOfPolys=\""
      << s.faces.size() << "\">\n"
      << "      <Points>\n"
         "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (std::size_t old : s.points) {
    const Vec3d& p = cut.points[old];
    out << "          " << number_text(p.x) << " " << number_text(p.y) << " " << number_text(p.z)
        << "\n";
  }
  out << "        </DataArray>\n      </Points>\n      <Polys>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t f : s.faces) {
    const auto& t = cut.triangles[f];
    out << "          " << s.point_index[t[0]] << " " << s.point_index[t[1]] << " "
        << s.point_index[t[2]] << "\n";
  }
  out << "        </DataArray>\n"
         "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < s.faces.size(); ++k)
    out << "          " << 3 * (k + 1) << "\n";
  out << "        </DataArray>\n      </Polys>\n      <CellData Scalars=\"region\">\n"
         "        <DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n";
  for (std::size_t f : s.faces)
    out << "          " << region_value(cut, what, f) << "\n";
  out << "        </DataArray>\n"
         "        <DataArray type=\"Int64\" Name=\"source_triangle\" format=\"ascii\">\n";
  for (std::size_t f : s.faces)
    out << "          " << cut.source_triangle[f] << "\n";
  out << "        </DataArray>\n      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

void write_region_ply(const CutMesh& cut, const RegionExport& what, std::ostream& out) {
  const Selection s = select(cut, what);
  out << "ply\nformat binary_little_endian 1.0\ncomment sketch3d "
      << (what.regions.empty() ? "region " + std::to_string(what.id) : std::string("regions"))
      << "\nelement vertex " << s.points.size() << "\n"
      << "property double x\nproperty double y\nproperty double z\n"
      << "element face " << s.faces.size() << "\n"
      << "property list uchar int vertex_indices\nproperty int region\n"
      << "property int source_triangle\nend_header\n";
  for (std::size_t old : s.points) {
    put(out, cut.points[old].x);
    put(out, cut.points[old].y);
    put(out, cut.points[old].z);
  }
  for (std::size_t f : s.faces) {
    put(out, static_cast<std::uint8_t>(3));
    for (std::uint32_t v : cut.triangles[f])
      put(out, static_cast<std::int32_t>(s.point_index[v]));
    put(out, static_cast<std::int32_t>(region_value(cut, what, f)));
    put(out, static_cast<std::int32_t>(cut.source_triangle[f]));
  }
}

void write_region_obj(const CutMesh& cut, const RegionExport& what, std::ostream& out) {
  const Selection s = select(cut, what);
  // The regions' ids, ascending (one group each), then the outside.
  std::vector<int> ids;
  if (what.regions.empty()) {
    ids.push_back(what.id);
  } else {
    ids.assign(what.regions.begin(), what.regions.end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    if (!ids.empty() && ids.front() == 0) ids.erase(ids.begin());
  }
  out << "# sketch3d region";
  for (int id : ids)
    out << " " << id;
  out << "\n";
  for (std::size_t old : s.points) {
    const Vec3d& p = cut.points[old];
    out << "v " << number_text(p.x) << " " << number_text(p.y) << " " << number_text(p.z) << "\n";
  }
  if (!what.inside_only) ids.push_back(0);
  for (int id : ids) {
    out << "g " << (id ? "region_" + std::to_string(id) : std::string("outside")) << "\n";
    for (std::size_t f : s.faces) {
      if (region_value(cut, what, f) != id) continue;
      const auto& t = cut.triangles[f];
      out << "f " << s.point_index[t[0]] + 1 << " " << s.point_index[t[1]] + 1 << " "
          << s.point_index[t[2]] + 1 << "\n";
    }
  }
}

void export_region(const CutMesh& cut, const RegionExport& what, const std::string& path) {
  RegionFormat format;
  try {
    format = region_format_of(path);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  std::ostringstream text;
  switch (format) {
    case RegionFormat::vtp:
      write_region_vtp(cut, what, text);
      break;
    case RegionFormat::ply:
      write_region_ply(cut, what, text);
      break;
    case RegionFormat::obj:
      write_region_obj(cut, what, text);
      break;
  }
  detail::write_file_atomically(path, text.str());
}

}  // namespace sketch
