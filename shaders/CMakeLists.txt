file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.glsl" "${CMAKE_CURRENT_SOURCE_DIR}/interface.h"
     "${CMAKE_CURRENT_SOURCE_DIR}/interpreter_layout.h")
sdfc_embed_files(TARGET sdfc_shader_files BASE "${CMAKE_CURRENT_SOURCE_DIR}" FILES ${shader_files})
target_sources(sdfc_shader_files PRIVATE embedded_files.cpp)
target_include_directories(sdfc_shader_files PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
