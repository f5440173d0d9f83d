# sdfc_embed_files(TARGET <name> NAMESPACE <ns> FILES <abs paths...> BASE <dir>)
# Generates a static library exposing every file as a std::string_view keyed by its
# path relative to BASE, so the compiler never reads shader snippets at run time.
function(sdfc_embed_files)
  cmake_parse_arguments(EMBED "" "TARGET;BASE" "FILES" ${ARGN})
  set(out_cpp "${CMAKE_CURRENT_BINARY_DIR}/${EMBED_TARGET}.cpp")
  add_custom_command(
    OUTPUT "${out_cpp}"
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DBASE=${EMBED_BASE} "-DFILES=${EMBED_FILES}"
            -P "${PROJECT_SOURCE_DIR}/cmake/EmbedFilesScript.cmake"
    DEPENDS ${EMBED_FILES} "${PROJECT_SOURCE_DIR}/cmake/EmbedFilesScript.cmake"
    COMMENT "Embedding ${EMBED_TARGET}"
    VERBATIM)
  add_library(${EMBED_TARGET} STATIC "${out_cpp}")
endfunction()
