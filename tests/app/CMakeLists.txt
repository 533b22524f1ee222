# SPDX-License-Identifier: GPL-3.0-or-later
# The real app under a (virtual) X server: real widgets, real mouse and tablet events.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)

# One Qt Test executable run as one ctest test labelled "app":
#   sketch_app_test(NAME TEST SOURCES... LIBRARY lib [DIALOGS] [DEFINITIONS defs...])
# Unless DIALOGS is given, the run has SKETCH3D_NO_DIALOGS=1 and private XDG folders.
function(sketch_app_test target test)
  cmake_parse_arguments(arg "DIALOGS" "LIBRARY" "SOURCES;DEFINITIONS" ${ARGN})
  add_executable(${target} ${arg_SOURCES} app_test_support.cpp)
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE ${arg_LIBRARY} Qt5::Test)
  target_compile_definitions(${target} PRIVATE SKETCH_APP="$<TARGET_FILE:sketch3d>"
    ${arg_DEFINITIONS})
  add_dependencies(${target} sketch3d)
  add_test(NAME ${test} COMMAND ${target})
  set_tests_properties(${test} PROPERTIES LABELS app TIMEOUT 600)
  if(NOT arg_DIALOGS)
    set_tests_properties(${test} PROPERTIES ENVIRONMENT
      "SKETCH3D_NO_DIALOGS=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/data")
  endif()
endfunction()

set(hid_data SKETCH_HID_DATA="${PROJECT_SOURCE_DIR}/tests/data/hid")

sketch_app_test(sketch_app_tests app SOURCES app_test.cpp image_compare.cpp LIBRARY sketch_gui
  DEFINITIONS SKETCH_BASELINES="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  SKETCH_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual"
  SKETCH_SAMPLE_SCAN="${PROJECT_SOURCE_DIR}/resources/sample/dragon.ply")

# Loading in the app: Cancel midway, load errors, warnings, scripted runs whose load fails.
sketch_app_test(sketch_loading_tests app_loading SOURCES loading_test.cpp LIBRARY sketch_gui
  DEFINITIONS SKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Pen tablets in the app: .hid replays, live (fake) devices, Record input, unplugging.
sketch_app_test(sketch_tablet_input_tests app_tablet_input SOURCES tablet_input_test.cpp
  LIBRARY sketch_gui DEFINITIONS ${hid_data})
target_link_libraries(sketch_tablet_input_tests PRIVATE sketch_test_support)

# The view's input and display: ribbons after a rotation, event timestamps, the saved pressure
# curve (Qt and HID pens, the dialog, a restart), the live preview's work per sample.
sketch_app_test(sketch_view_input_tests app_view_input SOURCES view_input_test.cpp
  LIBRARY sketch_gui DEFINITIONS ${hid_data})

# Crash recovery: the real app as processes (SIGKILL, two at once, scripted runs), each test with
# its own HOME and XDG folders; no SKETCH3D_NO_DIALOGS, so a dialog would show as a timeout.
sketch_app_test(sketch_recovery_tests app_recovery SOURCES recovery_test.cpp
  LIBRARY sketch::sketch DIALOGS DEFINITIONS ${hid_data})

# Annotating: closing a drawn loop into a region, undo and redo of it.
sketch_app_test(sketch_annotation_app_tests app_annotation SOURCES annotation_app_test.cpp
  LIBRARY sketch_gui)

# Annotations shown: regions filled on the mesh, markups, the Measurements panel, the README's
# annotated-scan picture (SKETCH3D_UPDATE_SCREENSHOTS=1 writes it into docs/images).
sketch_app_test(sketch_measurements_app_tests app_measurements SOURCES measurements_app_test.cpp
  LIBRARY sketch_gui DEFINITIONS SKETCH_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual"
  SKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKETCH_SAMPLE_SCAN="${PROJECT_SOURCE_DIR}/resources/sample/dragon.ply")

# The Landmark, Line and Angle tools and the Close command: templates walked through with real
# clicks and keys, dragging on the surface, erasing; undo and redo of every step.
sketch_app_test(sketch_landmark_app_tests app_landmarks SOURCES landmark_app_test.cpp
  LIBRARY sketch_gui)

# The Geodesic tool on the bundled scan beside a Line's chord, and the README's picture of both
# (SKETCH3D_UPDATE_SCREENSHOTS=1 writes it into docs/images).
sketch_app_test(sketch_geodesic_app_tests app_geodesic SOURCES geodesic_app_test.cpp
  LIBRARY sketch_gui DEFINITIONS SKETCH_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual"
  SKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKETCH_SAMPLE_SCAN="${PROJECT_SOURCE_DIR}/resources/sample/dragon.ply")

# The Edit tool: a knot of a curve on the bundled scan dragged with real events, and the README's
# picture of an edited curve (SKETCH3D_UPDATE_SCREENSHOTS=1 writes it into docs/images).
sketch_app_test(sketch_edit_app_tests app_edit SOURCES edit_app_test.cpp
  LIBRARY sketch_gui DEFINITIONS SKETCH_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual"
  SKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKETCH_SAMPLE_SCAN="${PROJECT_SOURCE_DIR}/resources/sample/dragon.ply")
