# Folder = target = dependency direction: core <- io <- editor <- render <- app; cli uses core + io.
add_library(paperfold_core STATIC
  core/options.cpp core/scene.cpp core/geometry.cpp core/curved_fold.cpp core/subdivision.cpp
  core/triangulation_cgal.cpp core/fold.cpp core/examples.cpp)
target_include_directories(paperfold_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paperfold_core PUBLIC pf_eigen PRIVATE pf_cgal)
target_compile_features(paperfold_core PUBLIC cxx_std_20)

pf_embed_files(TARGET paperfold_assets NAMESPACE paperfold::assets FILES
  ${PROJECT_SOURCE_DIR}/assets/default.json)

add_library(paperfold_io STATIC io/scene_json.cpp io/obj.cpp io/report.cpp)
target_include_directories(paperfold_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paperfold_io PUBLIC paperfold_core PRIVATE pf_json paperfold_assets)

if(PAPERFOLD_BUILD_STUDIO)
  add_subdirectory(studio_targets)
endif()

add_executable(paperfold cli/main.cpp cli/commands.cpp)
target_link_libraries(paperfold PRIVATE paperfold_core paperfold_io pf_cli11)
if(PAPERFOLD_BUILD_STUDIO)
  target_link_libraries(paperfold PRIVATE paperfold_app)
  target_compile_definitions(paperfold PRIVATE PAPERFOLD_HAS_STUDIO=1)
endif()
