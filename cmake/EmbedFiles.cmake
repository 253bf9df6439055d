# pf_embed_files(TARGET name NAMESPACE ns FILES a b ...): compiles the files' bytes into a static
# library exposing `std::string_view ns::<stem_ext>()` and `ns::find(name)`, so the binary runs anywhere.
function(pf_embed_files)
  cmake_parse_arguments(E "" "TARGET;NAMESPACE" "FILES" ${ARGN})
  set(out_cpp ${CMAKE_CURRENT_BINARY_DIR}/${E_TARGET}_embedded.cpp)
  set(script ${PROJECT_SOURCE_DIR}/cmake/embed.cmake)
  string(REPLACE ";" "|" files_arg "${E_FILES}")
  add_custom_command(OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DNS=${E_NAMESPACE} "-DFILES=${files_arg}" -P ${script}
    DEPENDS ${E_FILES} ${script}
    COMMENT "Embedding ${E_TARGET}" VERBATIM)
  add_library(${E_TARGET} STATIC ${out_cpp})
endfunction()
