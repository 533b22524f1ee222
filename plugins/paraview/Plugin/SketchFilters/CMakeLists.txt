# The filters and readers, as one VTK module linked into the plugin. The helpers (VTK <-> libsketch
# adapter, MPI reduction) are private sources of the same module.
set(classes
  vtkSketchCurveOnSurface
  vtkSketchDocumentReader
  vtkSketchStrokeProjection
  vtkSketchTriangleNumbering)
set(private_sources
  sketch_parallel.cxx
  sketch_vtk_adapter.cxx)
set(private_headers
  sketch_parallel.h
  sketch_vtk_adapter.h)
vtk_module_add_module(SketchFilters
  FORCE_STATIC
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(SketchFilters PRIVATE sketch::sketch)
paraview_add_server_manager_xmls(XMLS Sketch.xml)
