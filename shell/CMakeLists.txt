# What every command-line shell (sdfc, sdfr, sdfview, sdfc-bench) shares,
# written over the public API alone: exit codes, -ferror-limit=, the
# quality-knob flags (from api::quality_knobs()).
add_library(sdfc_shell INTERFACE)
target_include_directories(sdfc_shell INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/..")  # "shell/..."
target_link_libraries(sdfc_shell INTERFACE CLI11::CLI11)
