# Safe output files, shared by the compiler's and the runtime's programs.
add_library(sdfc_io STATIC output_file.cpp)
target_include_directories(sdfc_io PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(sdfc_io PUBLIC cxx_std_20)
target_link_libraries(sdfc_io PRIVATE fmt::fmt-header-only)
