# SPDX-License-Identifier: GPL-3.0-or-later
# The filters and readers, as one VTK module linked into the plugin. The helpers (surfaces, their
# cache, curves as polydata, MPI reduction) are private sources of the same module; the
# vtkPolyData <-> TriangleMesh adapter is the app's (adapters/vtk).
set(classes
  vtkSketchCurveOnSurface
  vtkSketchDocumentReader
  vtkSketchStrokeProjection
  vtkSketchTriangleNumbering)
set(private_sources
  sketch_curve_data.cxx
  sketch_parallel.cxx
  sketch_surface_cache.cxx
  sketch_surface_piece.cxx)
set(private_headers
  sketch_curve_data.h
  sketch_parallel.h
  sketch_surface_cache.h
  sketch_surface_piece.h)
vtk_module_add_module(SketchFilters
  FORCE_STATIC
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SketchFilters PRIVATE sketch::sketch sketch::vtk_adapter)
# The default_values of the stroke settings are libsketch's (SKETCH_DEFAULT_*, see
# cmake/SketchStrokeDefaults.cmake).
configure_file(Sketch.xml.in ${CMAKE_CURRENT_BINARY_DIR}/Sketch.xml @ONLY)
paraview_add_server_manager_xmls(XMLS ${CMAKE_CURRENT_BINARY_DIR}/Sketch.xml)
