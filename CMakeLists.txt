cmake_minimum_required(VERSION 3.25)
project(paperfold VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PAPERFOLD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PAPERFOLD_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(PAPERFOLD_BUILD_STUDIO "Build the GLFW/ImGui studio (needs GL)" ON)
option(PAPERFOLD_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PAPERFOLD_BUILD_PYTHON "Build the Python module (pybind11) into build/python" ON)
option(PAPERFOLD_FUZZ "Build the libFuzzer targets (clang) and their bounded runs as tests" OFF)
option(PAPERFOLD_UNITY "Unity builds: each target's sources compiled together in batches (a build from scratch takes less time)" ON)
if(PAPERFOLD_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

add_compile_options(-Wall -Wextra)
# The static libraries also go into the Python module (a shared object).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# A compiler cache, when install-deps.sh has installed one: rebuilds after a checkout of the same
# sources cost seconds. Never required; the build is the same without it.
find_program(PAPERFOLD_CCACHE ccache)
if(PAPERFOLD_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PAPERFOLD_CCACHE})
endif()

if(PAPERFOLD_SANITIZE OR PAPERFOLD_FUZZ)
  set(PAPERFOLD_BUILD_PYTHON OFF)  # a sanitized module would need the runtime preloaded into python3
  add_compile_options(-fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PAPERFOLD_FUZZ)
  # Libraries and tests instrumented for libFuzzer's coverage as well as the sanitizers (clang): the
  # same objects serve the unit tests and the fuzz targets, and only the fuzz targets link
  # libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
elseif(PAPERFOLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined)
endif()

include(third_party/dependencies.cmake)
include(cmake/EmbedFiles.cmake)

add_subdirectory(src)
include(cmake/Install.cmake)

if(PAPERFOLD_BUILD_TESTS OR PAPERFOLD_FUZZ)
  enable_testing()
endif()
if(PAPERFOLD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PAPERFOLD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
