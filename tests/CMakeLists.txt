include(GoogleTest)
add_library(paperfold_testing STATIC support/truth.cpp support/crease_truths.cpp support/curved_truths.cpp support/crumpled_truths.cpp)
target_include_directories(paperfold_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paperfold_testing PUBLIC paperfold_core)

add_executable(core_tests core/fold_test.cpp core/mesh_invariants_test.cpp core/sheet/scene_test.cpp core/sheet/polygon_test.cpp core/sheet/holes_test.cpp core/sheet/pieces_test.cpp core/sheet/cuts_test.cpp
  core/mesh/mesh_edges_test.cpp core/mesh/occlusion_test.cpp core/creases/prescribed_test.cpp core/creases/crease_angles_test.cpp core/creases/crease_solver_test.cpp core/creases/holes_and_cuts_test.cpp core/creases/levenberg_marquardt_test.cpp
  core/method/curved_fold_test.cpp core/method/sharp_crease_test.cpp core/method/subdivision_memo_test.cpp core/method/min_error_triangulation_test.cpp core/checks/self_intersection_test.cpp
  core/polish/polish_test.cpp core/animation/animation_test.cpp support/curved_truths_test.cpp support/crumpled_truths_test.cpp)
target_link_libraries(core_tests PRIVATE paperfold_testing GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
# The core's rooms include only downwards (src/CMakeLists.txt draws the direction).
add_test(NAME core.rooms COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/core/rooms.cmake)

add_executable(io_tests io/scene_json_test.cpp io/obj_test.cpp io/formats_test.cpp io/svg_test.cpp io/fold_creases_test.cpp io/image_test.cpp io/animation_formats_test.cpp)
# Each of these has helpers named like another file's (parse, tmp): compiled on their own.
set_source_files_properties(io/svg_test.cpp io/image_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(io_tests PRIVATE paperfold_io paperfold_testing pf_json pf_stb pf_tinygltf GTest::gtest_main)
target_compile_definitions(io_tests PRIVATE PAPERFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

add_executable(editor_tests editor/editor_test.cpp editor/paper_drag_test.cpp editor/crease_drag_test.cpp)
target_link_libraries(editor_tests PRIVATE paperfold_editor paperfold_testing GTest::gtest_main)
gtest_discover_tests(editor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# CLI tests run the real binary on the assets and read its report.
add_executable(cli_tests cli/cli_test.cpp cli/bad_input_test.cpp)
target_link_libraries(cli_tests PRIVATE pf_json GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  PAPERFOLD_BIN="$<TARGET_FILE:paperfold>" PAPERFOLD_ASSETS="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(cli_tests paperfold)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

if(PAPERFOLD_BUILD_BENCH)
  add_executable(fold_bench bench/fold_bench.cpp)
  target_link_libraries(fold_bench PRIVATE paperfold_testing paperfold_editor benchmark::benchmark)
  add_executable(drag_battery bench/drag_battery.cpp)
  target_link_libraries(drag_battery PRIVATE paperfold_editor)
  add_executable(crease_slider bench/crease_slider.cpp)
  target_link_libraries(crease_slider PRIVATE paperfold_io)
  add_executable(fold_files bench/fold_files.cpp)
  target_link_libraries(fold_files PRIVATE paperfold_io paperfold_testing)
  # The published comparison (tests/bench/comparison/benchmarks.md): paperfold, CGAL hole filling
  # and a spring sheet on the same contours. CGAL's fair() solves with Eigen.
  add_library(paperfold_baselines STATIC bench/baselines/hole_fill.cpp bench/baselines/spring_sheet.cpp bench/baselines/measure.cpp bench/baselines/pattern_mesh.cpp)
  set_source_files_properties(bench/baselines/pattern_mesh.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)  # its own CGAL kernel alias
  target_include_directories(paperfold_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bench)
  target_link_libraries(paperfold_baselines PUBLIC paperfold_core PRIVATE pf_cgal pf_eigen)
  target_compile_definitions(paperfold_baselines PRIVATE CGAL_EIGEN3_ENABLED)
  # The baselines' own tests (each baseline meets its contour and stays a sheet) are built with the
  # benchmarks and run as `build/tests/baselines_tests` before a comparison is published.
  add_executable(baselines_tests bench/baselines_test.cpp)
  target_link_libraries(baselines_tests PRIVATE paperfold_baselines GTest::gtest_main)
  add_executable(compare_methods bench/compare_methods.cpp)
  target_link_libraries(compare_methods PRIVATE paperfold_baselines)
  target_compile_definitions(compare_methods PRIVATE PAPERFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(quality_table bench/quality_table.cpp)
  target_link_libraries(quality_table PRIVATE paperfold_testing)
  add_executable(curved_truths bench/curved_truths.cpp)
  target_link_libraries(curved_truths PRIVATE paperfold_baselines paperfold_testing)
  add_executable(curved_where bench/curved_where.cpp)
  target_link_libraries(curved_where PRIVATE paperfold_testing)
  add_executable(crumpled_outlines bench/crumpled_outlines.cpp)
  target_link_libraries(crumpled_outlines PRIVATE paperfold_baselines paperfold_testing)
  add_executable(polish_table bench/polish_table.cpp)
  target_link_libraries(polish_table PRIVATE paperfold_testing)
  add_executable(crease_table bench/crease_table.cpp)
  target_link_libraries(crease_table PRIVATE paperfold_testing paperfold_io)
  # The benchmark programs are built on request (`cmake --build --preset default --target benchmarks`):
  # no test runs them, and CI's build is shorter without them (CGAL's hole filling alone is a minute).
  set(PF_BENCHMARKS fold_bench drag_battery crease_slider fold_files compare_methods quality_table curved_truths
    curved_where crumpled_outlines polish_table crease_table baselines_tests)
  set_target_properties(${PF_BENCHMARKS} paperfold_baselines PROPERTIES EXCLUDE_FROM_ALL ON)
  add_custom_target(benchmarks DEPENDS ${PF_BENCHMARKS})
endif()

if(PAPERFOLD_BUILD_STUDIO)
  include(${CMAKE_CURRENT_SOURCE_DIR}/studio_tests.cmake OPTIONAL)
endif()

if(PAPERFOLD_BUILD_PYTHON)
  # The Python module, with Debian's pytest, against the CLI it wraps.
  add_test(NAME python.module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.module PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PAPERFOLD_CLI=$<TARGET_FILE:paperfold>;PAPERFOLD_ASSETS=${PROJECT_SOURCE_DIR}/assets")
endif()

if(NOT PAPERFOLD_SANITIZE)
  # The installed CMake package, used by an outside project (configured, built and run; ~1 min).
  add_test(NAME package.consumer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.consumer PROPERTIES TIMEOUT 600)
  if(PAPERFOLD_BUILD_PYTHON)
    set_tests_properties(package.consumer PROPERTIES ENVIRONMENT "PYTHON3=${Python3_EXECUTABLE}")
  endif()
endif()
