# Seeds a corpus and runs one fuzzer for SECONDS; a crash, leak or sanitizer report fails the test.
file(MAKE_DIRECTORY ${CORPUS})
if(FUZZ_TARGET STREQUAL "fold_file")
  file(GLOB seeds ${SHARED}/*.fold)
elseif(FUZZ_TARGET STREQUAL "svg_file")
  file(GLOB seeds ${CMAKE_CURRENT_LIST_DIR}/svg_seeds/*.svg)
else()
  file(GLOB seeds ${ASSETS}/*.json)
endif()
foreach(s IN LISTS seeds)
  get_filename_component(n ${s} NAME)
  file(COPY_FILE ${s} ${CORPUS}/seed_${n} ONLY_IF_DIFFERENT)
endforeach()
execute_process(COMMAND ${FUZZER} ${CORPUS} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
                        -max_len=65536 -print_final_stats=1
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzz_${FUZZ_TARGET} found a problem (exit ${rc}); the reproducer is in the build directory")
endif()
