// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli: the headless face of sketch3d. No X server, no Qt.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "sketch/document/document.h"
#include "sketch/mesh/off_file.h"

namespace {

constexpr const char* kUsage =
    "usage: sketch3d-cli COMMAND [OPTIONS]\n"
    "\n"
    "commands:\n"
    "  raycast --mesh M --rays R [--out H] [--builder sah|median] [--any-hit]\n"
    "      cast rays ('ox oy oz dx dy dz' a line) at a mesh; one line per ray:\n"
    "      '1 t triangle b1 b2' for a hit, '0 -1 -1 0 0' for a miss ('1'/'0' with --any-hit)\n"
    "  info --mesh M\n"
    "      triangle count, bounds and BVH statistics for both builders\n"
    "  hid list [--all]\n"
    "      pen tablets (HID usage page 0x0D) and their pen reports\n"
    "  hid replay FILE.hid [--viewport W H] [--out samples.csv] [--rotation 0|90|180|270]\n"
    "             [--stretch] [--area \"u0 v0 u1 v1\"] [--pressure-gamma G]\n"
    "      decode a hid-recorder capture: 'time,u,v,pressure,tilt_x,tilt_y,in_range,tip,\n"
    "      eraser,barrel' (+ ',x,y' display coordinates with --viewport) per pen report\n"
    "  hid record --device /dev/hidrawN --seconds N --out FILE.hid\n"
    "      capture a device's reports in hid-recorder format (docs/tablet.md)\n"
    "  project --mesh M... [--plane \"px py pz nx ny nz\"]... --camera C --stroke S --out O\n"
    "          [--placement meshes|plane|meshes-then-plane|first-hit-depth]\n"
    "          [--on-miss split|plane] [--tolerance-px T] [--close-px N] [--label L]\n"
    "          [--bench N]\n"
    "      project a stroke (CSV x,y,pressure,time) into the scene; O is .csv (one row per\n"
    "      sample: index,hit,x,y,z,surface,triangle,b1,b2), .sketch.json or .vtp\n"
    "  fit DOC [--tolerance-px T] [--reproject] --out DOC2\n"
    "      refit every stroke from its retained points (or its raw samples, --reproject)\n"
    "  export DOC [--format vtp|obj|csv|mrk.json|pp|wadm.jsonld] [--coordinates LPS|RAS]\n"
    "         --out F\n"
    "      the document's curves as VTK PolyData, OBJ or CSV; every annotation as 3D Slicer\n"
    "      markups or W3C Web Annotations; landmarks as MeshLab PickPoints\n"
    "  measure DOC [--mesh M]... [--no-meshes] [--csv OUT]\n"
    "      one row per annotation: id,kind,label,category,length,surface_length,chord,area,\n"
    "      perimeter,angle,points (areas of closed curves need the meshes)\n"
    "  edit DOC [--mesh M]... --curve ID --move-point K --to \"x y z\" --out DOC2\n"
    "      moves knot K (0-based) of a drawn curve to the surface point nearest x y z\n"
    "  region DOC [--mesh M]... [--id N] [--inside-only] --out F.vtp|F.ply|F.obj\n"
    "      the mesh cut along every closed curve (or the one --id names), with face arrays\n"
    "      region (the annotation id, 0 outside) and source_triangle\n"
    "  import DOC [--mesh M]... --from F.mrk.json|F.pp [--max-distance D] --out DOC2\n"
    "      3D Slicer markups or MeshLab picked points snapped onto the meshes; residuals on "
    "stderr\n"
    "  transfer DOC --from-mesh A --to-mesh B [--transform \"m00 ... m33\"] [--max-distance D]\n"
    "           [--max-normal-angle DEG] [--csv POINTS.csv] --out DOC2\n"
    "      move the annotations from mesh A onto mesh B (another version of the scan); flagged\n"
    "      points on stderr; the last line on stdout is 'transferred N, flagged F, residual ...'\n"
    "  geodesic --mesh M --from \"x y z\" --to \"x y z\" [--via \"x y z\"]... [--out F.csv|F.vtp]\n"
    "      the exact shortest path over the mesh between the points snapped onto it\n"
    "      (index,x,y,z,triangle,b1,b2 per point); the last line on stdout is 'length L'\n"
    "  distance --mesh M --from \"x y z\" [--from \"x y z\"]... --out F.vtp [--spacing S]\n"
    "      the geodesic distance (heat method) from the points to every vertex: the mesh with\n"
    "      point data geodesic_distance; iso-lines every S in F.isolines.vtp; the last line\n"
    "      on stdout is 'distance max D'\n"
#ifdef SKETCH_HAVE_BENCH
    "  bench --mesh M [--rays R | --kind stroke|mixed|random --count N] [--engines a,b,...]\n"
    "        [--threads T] [--build-threads B] [--reps K] [--edge-rays E] [--json]\n"
    "      the same rays through sketch, Embree, CGAL and VTK (docs/performance.md)\n"
    "  bench-mesh --mesh M --out O.ply [--subdivide 4,3]\n"
    "      a bigger mesh for the bench: each step splits every triangle in 4 (edge midpoints)\n"
    "      or 3 (centroid)\n"
#endif
    "\n"
    "meshes: .ply .obj .stl .vtp .vtk .off\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "raycast") return sketch::cli::run_raycast(args);
    if (command == "info") return sketch::cli::run_info(args);
    if (command == "hid") return sketch::cli::run_hid(args);
    if (command == "project") return sketch::cli::run_project(args);
    if (command == "fit") return sketch::cli::run_fit(args);
    if (command == "export") return sketch::cli::run_export(args);
    if (command == "edit") return sketch::cli::run_edit(args);
    if (command == "measure") return sketch::cli::run_measure(args);
    if (command == "region") return sketch::cli::run_region(args);
    if (command == "import") return sketch::cli::run_import(args);
    if (command == "transfer") return sketch::cli::run_transfer(args);
    if (command == "geodesic") return sketch::cli::run_geodesic(args);
    if (command == "distance") return sketch::cli::run_distance(args);
#ifdef SKETCH_HAVE_BENCH
    if (command == "bench") return sketch::cli::run_bench(args);
    if (command == "bench-mesh") return sketch::cli::run_bench_mesh(args);
#endif
    std::fprintf(stderr, "sketch3d-cli: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const sketch::cli::UsageError& e) {
    std::fprintf(stderr, "sketch3d-cli %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const sketch::ParseError& e) {  // every reader's bad input: meshes, documents, ...
    std::fprintf(stderr, "sketch3d-cli %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sketch3d-cli %s: error: %s\n", command.c_str(), e.what());
    return 1;
  }
}
