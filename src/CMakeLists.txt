# Folder = target = dependency direction: core <- io <- editor <- render <- app; cli uses core + io.
#
# The core in rooms, each its own target, each linking only the rooms below it:
#   core/sheet    the sheet's data and plane geometry (types, options, polygon, holes, scene, CGAL triangulation)
#   core/mesh     the fold mesh, its edges, statistics and ambient occlusion (CGAL)        <- sheet
#   core/tree     the subdivision tree: regions and splits                                 <- sheet
#   core/creases  crease patterns: prescribed creases, the crease arrangement and its solver    <- tree, mesh, sheet
#   core/method   the paper's §3: the recursion and the fold kinds it splits with          <- creases, tree, sheet
#   core/checks   self-intersections (CGAL)                                                <- mesh, tree
#   core/polish   the global polish                                                        <- checks, mesh
#   core/fold.h   the public entry, fold()                                                 <- polish, method, ...
#   core/animation, core/examples                                                          <- fold / sheet
# paperfold_core is all of them: what the io, the editor, the studio and users link.
function(pf_core_room name)
  cmake_parse_arguments(R "" "" "SOURCES;DEPENDS;PRIVATE" ${ARGN})
  add_library(paperfold_${name} STATIC ${R_SOURCES})
  # Installed as include/paperfold/core/<room>/*.h: <paperfold/core/fold.h> for users, "core/..." inside.
  target_include_directories(paperfold_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/paperfold>)
  target_link_libraries(paperfold_${name} PUBLIC pf_eigen ${R_DEPENDS} PRIVATE ${R_PRIVATE})
  target_compile_features(paperfold_${name} PUBLIC cxx_std_20)
endfunction()
pf_core_room(core_sheet SOURCES core/sheet/options.cpp core/sheet/geometry.cpp core/sheet/polygon.cpp core/sheet/holes.cpp core/sheet/cuts.cpp core/sheet/pieces.cpp core/sheet/scene.cpp
  core/sheet/triangulation_cgal.cpp PRIVATE pf_cgal)
pf_core_room(core_mesh SOURCES core/mesh/mesh.cpp core/mesh/mesh_edges.cpp core/mesh/occlusion_cgal.cpp
  DEPENDS paperfold_core_sheet PRIVATE pf_cgal)
pf_core_room(core_tree SOURCES core/tree/tree.cpp DEPENDS paperfold_core_sheet)
pf_core_room(core_creases SOURCES core/creases/prescribed.cpp core/creases/crease_bridges.cpp core/creases/crease_sheet.cpp
  core/creases/crease_solver.cpp core/creases/fold_angle_solver.cpp core/creases/crease_pattern.cpp DEPENDS paperfold_core_tree paperfold_core_mesh paperfold_core_sheet)
pf_core_room(core_method SOURCES core/method/subdivision.cpp core/method/chord_search.cpp core/method/curved_fold.cpp core/method/bent_fold.cpp
  core/method/sharp_crease.cpp core/method/subdivision_memo.cpp core/method/curved_crease.cpp core/method/cut_tips.cpp core/method/min_error_triangulation.cpp
  DEPENDS paperfold_core_creases paperfold_core_tree paperfold_core_sheet)
pf_core_room(core_checks SOURCES core/checks/self_intersection_cgal.cpp DEPENDS paperfold_core_mesh paperfold_core_tree
  PRIVATE pf_cgal)
pf_core_room(core_polish SOURCES core/polish/polish.cpp DEPENDS paperfold_core_checks paperfold_core_mesh)
pf_core_room(core_fold SOURCES core/fold.cpp DEPENDS paperfold_core_polish paperfold_core_checks paperfold_core_method
  paperfold_core_mesh)
pf_core_room(core_animation SOURCES core/animation/animation.cpp core/animation/fold_sweep.cpp DEPENDS paperfold_core_fold)
pf_core_room(core_examples SOURCES core/examples/examples.cpp core/examples/holed_examples.cpp core/examples/cut_examples.cpp DEPENDS paperfold_core_sheet)
set(PF_CORE_ROOMS paperfold_core_sheet paperfold_core_mesh paperfold_core_tree paperfold_core_creases paperfold_core_method
  paperfold_core_checks paperfold_core_polish paperfold_core_fold paperfold_core_animation paperfold_core_examples
  PARENT_SCOPE)
add_library(paperfold_core INTERFACE)
target_link_libraries(paperfold_core INTERFACE paperfold_core_fold paperfold_core_animation paperfold_core_examples)

# Example scenes are compiled in: the default scene and the studio's Examples menu work from anywhere.
file(GLOB PF_ASSET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/*.json)
pf_embed_files(TARGET paperfold_assets NAMESPACE paperfold::assets FILES ${PF_ASSET_FILES})

# The order makes the unity batches: the JSON and glTF readers together, the SVG and image ones after.
add_library(paperfold_io STATIC io/files.cpp io/scene_json.cpp io/obj.cpp io/report.cpp io/fold_format.cpp io/fold_unfold.cpp
  io/mesh_formats.cpp io/animation_formats.cpp io/svg_paths.cpp io/svg_format.cpp io/sheet_cuts.cpp io/image.cpp io/fold_border.cpp)
target_include_directories(paperfold_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(paperfold_io PUBLIC paperfold_core PRIVATE pf_json pf_stb pf_tinygltf pf_pugixml paperfold_assets)

add_library(paperfold_editor STATIC editor/editor.cpp editor/paper_drag.cpp editor/paper_drag_solver.cpp editor/make_valid.cpp editor/gesture.cpp editor/crease_drag.cpp editor/drag_run.cpp)
target_include_directories(paperfold_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(paperfold_editor PUBLIC paperfold_core PRIVATE pf_json)

if(PAPERFOLD_BUILD_STUDIO)
  file(GLOB PF_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
       ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.geom)
  pf_embed_files(TARGET paperfold_shaders NAMESPACE paperfold::shaders FILES ${PF_SHADER_FILES})
  # Clips (GIF, MP4, PNG folders) through FFmpeg: a format, but only the studio writes them, so it is
  # not part of paperfold_io (the package's users do not need FFmpeg).
  add_library(paperfold_clip STATIC io/clip_writer.cpp)
  target_include_directories(paperfold_clip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(paperfold_clip PRIVATE pf_ffmpeg pf_stb)
  add_library(paperfold_render STATIC render/render.cpp)
  target_include_directories(paperfold_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(paperfold_render PUBLIC pf_gl PRIVATE paperfold_shaders)
  add_library(paperfold_app STATIC app/session.cpp app/views.cpp app/buffers.cpp app/input.cpp app/panel.cpp
    app/screenshot.cpp app/window.cpp app/view_command.cpp app/worker.cpp app/timeline.cpp app/presentation.cpp app/record.cpp)
  target_include_directories(paperfold_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(paperfold_app PUBLIC paperfold_core paperfold_io paperfold_clip paperfold_editor paperfold_render
    PRIVATE pf_imgui pf_glfw pf_glm pf_stb paperfold_assets Threads::Threads)
endif()

add_executable(paperfold cli/main.cpp cli/commands.cpp cli/drag_command.cpp cli/animate_command.cpp)
set_target_properties(paperfold PROPERTIES UNITY_BUILD OFF)  # each subcommand file has its own refuse()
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
