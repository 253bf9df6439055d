# Window tests: the real studio window under Xvfb (Mesa llvmpipe when there is no GPU), each test
# with its own timeout so a hung GL context fails one test instead of stalling CI.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_executable(view_tests app/view_test.cpp)
target_link_libraries(view_tests PRIVATE pf_stb GTest::gtest_main)
target_compile_definitions(view_tests PRIVATE
  PAPERFOLD_BIN="$<TARGET_FILE:paperfold>" PAPERFOLD_ASSETS="${PROJECT_SOURCE_DIR}/assets" XVFB_RUN="${XVFB_RUN}"
  PAPERFOLD_E2E="${CMAKE_CURRENT_SOURCE_DIR}/app/drag_e2e.sh")
add_dependencies(view_tests paperfold)
gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
