# The real app under a (virtual) X server: real widgets, real mouse and tablet events.
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
add_executable(sketch_app_tests app_test.cpp app_test_support.cpp image_compare.cpp)
set_target_properties(sketch_app_tests PROPERTIES AUTOMOC ON)
target_link_libraries(sketch_app_tests PRIVATE sketch_gui Qt5::Test)
target_compile_definitions(sketch_app_tests PRIVATE
  SKETCH_APP="$<TARGET_FILE:sketch3d>"
  SKETCH_BASELINES="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  SKETCH_ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual"
  SKETCH_SAMPLE_SCAN="${PROJECT_SOURCE_DIR}/resources/sample/dragon.ply")
add_dependencies(sketch_app_tests sketch3d)
add_test(NAME app COMMAND sketch_app_tests)
set_tests_properties(app PROPERTIES LABELS app TIMEOUT 600
  ENVIRONMENT "SKETCH3D_NO_DIALOGS=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/data")

# Loading in the app: Cancel midway, load errors, warnings, scripted runs whose load fails.
add_executable(sketch_loading_tests loading_test.cpp app_test_support.cpp)
set_target_properties(sketch_loading_tests PROPERTIES AUTOMOC ON)
target_link_libraries(sketch_loading_tests PRIVATE sketch_gui Qt5::Test)
target_compile_definitions(sketch_loading_tests PRIVATE SKETCH_APP="$<TARGET_FILE:sketch3d>"
  SKETCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sketch_loading_tests sketch3d)
add_test(NAME app_loading COMMAND sketch_loading_tests)
set_tests_properties(app_loading PROPERTIES LABELS app TIMEOUT 600
  ENVIRONMENT "SKETCH3D_NO_DIALOGS=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/data")

# Pen tablets in the app: .hid replays, live (fake) devices, Record input, unplugging.
add_executable(sketch_tablet_input_tests tablet_input_test.cpp app_test_support.cpp)
set_target_properties(sketch_tablet_input_tests PROPERTIES AUTOMOC ON)
target_link_libraries(sketch_tablet_input_tests PRIVATE sketch_gui Qt5::Test)
target_compile_definitions(sketch_tablet_input_tests PRIVATE
  SKETCH_APP="$<TARGET_FILE:sketch3d>"
  SKETCH_HID_DATA="${PROJECT_SOURCE_DIR}/tests/data/hid")
add_dependencies(sketch_tablet_input_tests sketch3d)
add_test(NAME app_tablet_input COMMAND sketch_tablet_input_tests)
set_tests_properties(app_tablet_input PROPERTIES LABELS app TIMEOUT 600
  ENVIRONMENT "SKETCH3D_NO_DIALOGS=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/data")

# The view's input and display: ribbons after a rotation, event timestamps, the saved pressure
# curve (Qt and HID pens, the dialog, a restart), the live preview's work per sample.
add_executable(sketch_view_input_tests view_input_test.cpp app_test_support.cpp)
set_target_properties(sketch_view_input_tests PROPERTIES AUTOMOC ON)
target_link_libraries(sketch_view_input_tests PRIVATE sketch_gui Qt5::Test)
target_compile_definitions(sketch_view_input_tests PRIVATE
  SKETCH_APP="$<TARGET_FILE:sketch3d>"
  SKETCH_HID_DATA="${PROJECT_SOURCE_DIR}/tests/data/hid")
add_dependencies(sketch_view_input_tests sketch3d)
add_test(NAME app_view_input COMMAND sketch_view_input_tests)
set_tests_properties(app_view_input PROPERTIES LABELS app TIMEOUT 600
  ENVIRONMENT "SKETCH3D_NO_DIALOGS=1;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg/data")

# Crash recovery: the real app as processes (SIGKILL, two at once, scripted runs), each test with
# its own HOME and XDG folders; no SKETCH3D_NO_DIALOGS, so a dialog would show as a timeout.
add_executable(sketch_recovery_tests recovery_test.cpp app_test_support.cpp)
set_target_properties(sketch_recovery_tests PROPERTIES AUTOMOC ON)
target_link_libraries(sketch_recovery_tests PRIVATE sketch::sketch Qt5::Test)
target_compile_definitions(sketch_recovery_tests PRIVATE
  SKETCH_APP="$<TARGET_FILE:sketch3d>"
  SKETCH_HID_DATA="${PROJECT_SOURCE_DIR}/tests/data/hid")
add_dependencies(sketch_recovery_tests sketch3d)
add_test(NAME app_recovery COMMAND sketch_recovery_tests)
set_tests_properties(app_recovery PROPERTIES LABELS app TIMEOUT 600)
