# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets for the tablet layer (the descriptor parser, the report decoder with the
# encoder as its inverse, the .hid reader), for the mesh readers (PLY, OBJ, OFF, STL) and for the
# text inputs: the .sketch.json document, camera.json, stroke CSV and the CLI's ray file. Needs clang
# (-fsanitize=fuzzer); each target runs for SKETCH_FUZZ_SECONDS as a ctest test labelled "fuzz".
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
#         -DSKETCH_BUILD_FUZZ=ON -DSKETCH_BUILD_APP=OFF -DSKETCH_BUILD_VALIDATION=OFF
#   ninja -C build-fuzz && ctest --test-dir build-fuzz -L fuzz
option(SKETCH_BUILD_FUZZ "Build the libFuzzer targets (clang only) and run them briefly in ctest" OFF)
set(SKETCH_FUZZ_SECONDS 6 CACHE STRING "Seconds each fuzz target runs under ctest, at most")
# A fixed seed and a fixed number of runs make the ctest runs repeatable (CI must not fail by
# chance); fuzz longer by hand with a random seed, e.g. fuzz_decoder -max_total_time=600.
set(SKETCH_FUZZ_RUNS 30000 CACHE STRING "Inputs each fuzz target tries under ctest")
# The four text-input targets (document, camera, stroke CSV, ray file) get less, so that the
# whole fuzz label stays within about a minute.
set(SKETCH_FUZZ_TEXT_SECONDS 3 CACHE STRING "Seconds each text-input fuzz target runs under ctest")
if(NOT SKETCH_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SKETCH_BUILD_FUZZ needs clang (found ${CMAKE_CXX_COMPILER_ID}): fuzz targets skipped")
  return()
endif()

get_property(tablet_sources GLOBAL PROPERTY SKETCH_TABLET_SOURCES)
# What every reader shares: the parse-error type and the number parser.
set(io_sources ${CMAKE_SOURCE_DIR}/libsketch/src/io/parse_error.cpp
  ${CMAKE_SOURCE_DIR}/libsketch/src/io/number_text.cpp)
set(seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE sketch::sketch)
add_test(NAME fuzz_seeds COMMAND fuzz_make_seeds ${CMAKE_SOURCE_DIR}/tests/data/hid ${seed_dir})
set_tests_properties(fuzz_seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_seeds)

# One libFuzzer target and its two ctest tests, labelled "fuzz":
#   sketch_fuzz_target(NAME SECONDS s SEEDS dir... SOURCES src... [FIXTURE f])
# fuzz_NAME_regressions replays tests/fuzz/regressions/NAME (inputs that once failed) first;
# fuzz_NAME runs from a fixed seed for SKETCH_FUZZ_RUNS inputs or `s` seconds, whichever ends
# first, over its scratch corpus, the SEEDS folders and the regressions.
function(sketch_fuzz_target name)
  cmake_parse_arguments(arg "" "SECONDS;FIXTURE" "SEEDS;SOURCES" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${arg_SOURCES} ${io_sources})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/libsketch/include)
  target_compile_features(${target} PRIVATE cxx_std_20)
  target_compile_options(${target} PRIVATE -g -O1 -fno-omit-frame-pointer
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${corpus})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  add_test(NAME ${target}_regressions
    COMMAND ${target} -runs=0 -rss_limit_mb=2048 ${regressions})
  set_tests_properties(${target}_regressions PROPERTIES LABELS fuzz TIMEOUT 60)
  add_test(NAME ${target}
    COMMAND ${target} -seed=1 -runs=${SKETCH_FUZZ_RUNS} -max_total_time=${arg_SECONDS}
      -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 ${corpus}
      ${arg_SEEDS} ${regressions})
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  if(arg_FIXTURE)
    set_tests_properties(${target} PROPERTIES FIXTURES_REQUIRED ${arg_FIXTURE})
  endif()
endfunction()

# The tablet layer; its seeds are made from tests/data/hid by fuzz_make_seeds.
foreach(name descriptor decoder recording)
  sketch_fuzz_target(${name} SECONDS ${SKETCH_FUZZ_SECONDS} SEEDS ${seed_dir}/${name}
    SOURCES ${name}_fuzz.cpp ${tablet_sources} FIXTURE fuzz_seeds)
endforeach()

# The mesh readers (PLY, OBJ, OFF, STL), each compiled directly from its sources (no TBB, nothing
# else of libsketch). Their seeds are committed (tests/fuzz/seeds/<format>: for PLY ASCII,
# both binary byte orders, the common and the general binary layouts); inputs that once failed
# stay in tests/fuzz/regressions/<format>.
foreach(format ply obj off stl)
  # OBJ and OFF are text read from a stream and share one target source; PLY and STL read a
  # buffer and share another.
  if(format STREQUAL "ply" OR format STREQUAL "stl")
    set(source buffer_mesh_fuzz.cpp)
  else()
    set(source text_mesh_fuzz.cpp)
  endif()
  sketch_fuzz_target(${format} SECONDS ${SKETCH_FUZZ_SECONDS}
    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${format}
    SOURCES ${source} ${CMAKE_SOURCE_DIR}/libsketch/src/mesh/${format}_file.cpp
      ${CMAKE_SOURCE_DIR}/libsketch/src/mesh/mesh.cpp
      ${CMAKE_SOURCE_DIR}/libsketch/src/bvh/huge_page_allocator.cpp)
  string(TOUPPER ${format} upper)
  target_compile_definitions(fuzz_${format} PRIVATE SKETCH_FUZZ_${upper})
endforeach()

# The text inputs: the .sketch.json document reader (with its writer, for the round trip and
# the preserved unknown keys), camera.json, stroke CSV and the ray file of sketch3d-cli
# (app/cli/ray_file.cpp, which needs neither Qt nor VTK). Each compiles the sources it needs;
# seeds are committed in tests/fuzz/seeds/<target>, regressions in tests/fuzz/regressions/<target>.
find_package(nlohmann_json 3 REQUIRED)
set(src ${CMAKE_SOURCE_DIR}/libsketch/src)
set(camera_sources ${src}/camera/camera.cpp ${src}/camera/camera_json.cpp
  ${src}/document/json_reading.cpp)
set(fuzz_camera_sources camera_fuzz.cpp ${camera_sources})
set(fuzz_stroke_csv_sources stroke_csv_fuzz.cpp ${src}/strokes/stroke_csv.cpp
  ${src}/strokes/stroke.cpp)
set(fuzz_ray_file_sources ray_file_fuzz.cpp ${CMAKE_SOURCE_DIR}/app/cli/ray_file.cpp)
foreach(name camera stroke_csv ray_file)
  sketch_fuzz_target(${name} SECONDS ${SKETCH_FUZZ_TEXT_SECONDS}
    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name} SOURCES ${fuzz_${name}_sources})
  target_include_directories(fuzz_${name} PRIVATE ${src} ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(fuzz_${name} PRIVATE nlohmann_json::nlohmann_json)
endforeach()

# The document and the importers reach most of libsketch (strokes, surface paths, the scene and
# its BVH): those targets link all of libsketch built again with the sanitizers.
get_target_property(core_sources sketch SOURCES)
list(TRANSFORM core_sources PREPEND ${CMAKE_SOURCE_DIR}/libsketch/ REGEX "^src/")
add_library(sketch_fuzz_core STATIC ${core_sources})
target_include_directories(sketch_fuzz_core PUBLIC ${CMAKE_SOURCE_DIR}/libsketch/include
  PRIVATE ${src})
target_compile_features(sketch_fuzz_core PUBLIC cxx_std_20)
# The whole copy at the portable SIMD level (x86-64-v2), which the kernels need.
target_compile_options(sketch_fuzz_core PRIVATE -g -O1 -fno-omit-frame-pointer -ffp-contract=off
  -march=x86-64-v2 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
target_compile_definitions(sketch_fuzz_core PRIVATE SKETCH_SIMD_LEVEL_SSE4)
find_package(TBB REQUIRED)
target_link_libraries(sketch_fuzz_core PRIVATE nlohmann_json::nlohmann_json PUBLIC TBB::tbb)
foreach(name document interop)
  sketch_fuzz_target(${name} SECONDS ${SKETCH_FUZZ_TEXT_SECONDS}
    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name} SOURCES ${name}_fuzz.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${src})
  target_link_libraries(fuzz_${name} PRIVATE sketch_fuzz_core nlohmann_json::nlohmann_json)
endforeach()
