# Window tests: the real studio window under Xvfb (Mesa llvmpipe when there is no GPU), each test
# with its own timeout so a hung GL context fails one test instead of stalling CI.
find_program(XVFB_RUN xvfb-run REQUIRED)
# The fold worker needs no window.
add_executable(worker_tests app/worker_test.cpp app/session_test.cpp)
target_link_libraries(worker_tests PRIVATE paperfold_app pf_imgui pf_glfw pf_glm GTest::gtest_main)
gtest_discover_tests(worker_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
add_executable(view_tests app/view_test.cpp app/presentation_test.cpp)
target_link_libraries(view_tests PRIVATE pf_stb GTest::gtest_main)
target_compile_definitions(view_tests PRIVATE
  PAPERFOLD_BIN="$<TARGET_FILE:paperfold>" PAPERFOLD_ASSETS="${PROJECT_SOURCE_DIR}/assets" XVFB_RUN="${XVFB_RUN}"
  PAPERFOLD_E2E="${CMAKE_CURRENT_SOURCE_DIR}/app/drag_e2e.sh" PAPERFOLD_HOVER_E2E="${CMAKE_CURRENT_SOURCE_DIR}/app/hover_e2e.sh")
add_dependencies(view_tests paperfold)
# Under the sanitizers: Mesa (llvmpipe) leaks driver option strings from a dlclose'd module that
# LeakSanitizer can neither name nor suppress, so the window tests keep ASan and UBSan but not leak
# checking; the engine, I/O, editor and CLI tests keep all three.
set(_view_env "")
if(PAPERFOLD_SANITIZE)
  set(_view_env ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
# One window test at a time (each starts its own Xvfb, and xvfb-run -a can race for a display), but
# beside the other tests rather than alone: the suite's wall time is not their sum.
gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RESOURCE_LOCK xvfb ${_view_env})
# Clips (FFmpeg), read back by ffprobe.
find_program(FFPROBE ffprobe REQUIRED)
add_executable(clip_tests io/clip_writer_test.cpp)
target_link_libraries(clip_tests PRIVATE paperfold_clip GTest::gtest_main)
gtest_discover_tests(clip_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
