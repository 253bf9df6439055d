# Folder = target = dependency direction: core <- io <- editor <- render <- app; cli uses core + io.
add_library(paperfold_core STATIC
  core/options.cpp core/scene.cpp core/animation.cpp core/geometry.cpp core/polygon.cpp core/prescribed.cpp core/crease_angles.cpp core/curved_fold.cpp core/curved_crease.cpp core/subdivision.cpp core/bent_fold.cpp
  core/triangulation_cgal.cpp core/self_intersection_cgal.cpp core/fold.cpp core/mesh_edges.cpp core/polish.cpp core/min_error_triangulation.cpp core/sharp_crease.cpp core/examples.cpp)
# Installed as include/paperfold/core/*.h: <paperfold/core/fold.h> for users, "core/..." inside the headers.
target_include_directories(paperfold_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/paperfold>)
target_link_libraries(paperfold_core PUBLIC pf_eigen PRIVATE pf_cgal)
target_compile_features(paperfold_core PUBLIC cxx_std_20)

# Example scenes are compiled in: the default scene and the studio's Examples menu work from anywhere.
file(GLOB PF_ASSET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/*.json)
pf_embed_files(TARGET paperfold_assets NAMESPACE paperfold::assets FILES ${PF_ASSET_FILES})

add_library(paperfold_io STATIC io/files.cpp io/scene_json.cpp io/obj.cpp io/report.cpp io/fold_format.cpp io/fold_unfold.cpp
  io/mesh_formats.cpp io/animation_formats.cpp io/svg_paths.cpp io/svg_format.cpp io/image.cpp)
target_include_directories(paperfold_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(paperfold_io PUBLIC paperfold_core PRIVATE pf_json pf_stb pf_tinygltf pf_pugixml paperfold_assets)

add_library(paperfold_editor STATIC editor/editor.cpp editor/paper_drag.cpp editor/paper_drag_solver.cpp editor/make_valid.cpp editor/gesture.cpp editor/drag_run.cpp)
target_include_directories(paperfold_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paperfold_editor PUBLIC paperfold_core PRIVATE pf_json)

if(PAPERFOLD_BUILD_STUDIO)
  file(GLOB PF_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
       ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.geom)
  pf_embed_files(TARGET paperfold_shaders NAMESPACE paperfold::shaders FILES ${PF_SHADER_FILES})
  add_library(paperfold_render STATIC render/render.cpp)
  target_include_directories(paperfold_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(paperfold_render PUBLIC pf_gl PRIVATE paperfold_shaders)
  add_library(paperfold_app STATIC app/session.cpp app/views.cpp app/buffers.cpp app/input.cpp app/panel.cpp
    app/screenshot.cpp app/window.cpp app/view_command.cpp app/worker.cpp app/timeline.cpp)
  target_include_directories(paperfold_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(paperfold_app PUBLIC paperfold_core paperfold_io paperfold_editor paperfold_render
    PRIVATE pf_imgui pf_glfw pf_glm pf_stb paperfold_assets Threads::Threads)
endif()

add_executable(paperfold cli/main.cpp cli/commands.cpp cli/drag_command.cpp cli/animate_command.cpp)
target_link_libraries(paperfold PRIVATE paperfold_core paperfold_io paperfold_editor pf_cli11 pf_json)
if(PAPERFOLD_BUILD_STUDIO)
  target_link_libraries(paperfold PRIVATE paperfold_app)
  target_compile_definitions(paperfold PRIVATE PAPERFOLD_HAS_STUDIO=1)
endif()

if(PAPERFOLD_BUILD_PYTHON)
  # `import paperfold` with PYTHONPATH=build/python. NO_EXTRAS: no LTO or stripping (the libraries are not LTO objects).
  pybind11_add_module(paperfold_python MODULE NO_EXTRAS python/module.cpp python/convert.cpp)
  set_target_properties(paperfold_python PROPERTIES OUTPUT_NAME paperfold CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  target_include_directories(paperfold_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(paperfold_python PRIVATE paperfold_core paperfold_io paperfold_editor)
  target_compile_definitions(paperfold_python PRIVATE PAPERFOLD_VERSION="${PROJECT_VERSION}")
endif()
