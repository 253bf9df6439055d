# An outside project using the installed package, as the README shows.
cmake_minimum_required(VERSION 3.25)
project(paperfold_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(paperfold 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE paperfold::io)
add_executable(core_only core_only.cpp)
target_link_libraries(core_only PRIVATE paperfold::core)
