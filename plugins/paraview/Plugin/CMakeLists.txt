# SPDX-License-Identifier: GPL-3.0-or-later
paraview_add_plugin(SketchPlugin
  VERSION "${PROJECT_VERSION}"
  MODULES SketchFilters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/SketchFilters/vtk.module"
  XML_DOCUMENTATION OFF)
