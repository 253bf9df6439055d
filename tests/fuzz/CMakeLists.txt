# libFuzzer targets: the scene reader, the FOLD and SVG readers, the fold engine on arbitrary
# polygons and the crease-pattern solver on arbitrary creases.
# Each also runs as a bounded test (FUZZ_SECONDS each) over a seed corpus made from assets/ and, when
# present, ../shared/fold-examples/ (the SVG reader: from tests/fuzz/svg_seeds/; copied at run time into the build tree, never into the repo).
set(FUZZ_SECONDS 6 CACHE STRING "Seconds per bounded fuzz run in the test suite")
foreach(target scene_json fold_file svg_file engine crease_pattern)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE paperfold_io -fsanitize=fuzzer)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${target})
  add_test(NAME fuzz_${target}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:fuzz_${target}> -DCORPUS=${corpus} -DFUZZ_TARGET=${target}
            -DASSETS=${PROJECT_SOURCE_DIR}/assets -DSHARED=${PROJECT_SOURCE_DIR}/../shared/fold-examples
            -DSECONDS=${FUZZ_SECONDS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
  set_tests_properties(fuzz_${target} PROPERTIES TIMEOUT 300)
endforeach()
