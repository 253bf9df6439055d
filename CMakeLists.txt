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

add_compile_options(-Wall -Wextra)

include(third_party/dependencies.cmake)
include(cmake/EmbedFiles.cmake)

add_subdirectory(src)

if(PAPERFOLD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
