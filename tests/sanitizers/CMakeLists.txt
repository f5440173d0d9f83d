# Sanitizer builds only: the leak checker's suppressions suppress the Vulkan
# driver's leaks and nothing of ours (tools/sanitizers/lsan.supp).
add_executable(leak_probe leak_probe.cpp)
target_link_libraries(leak_probe PRIVATE sdfc_runtime sdfc_compiler sdfc_shader_files)
add_test(NAME sanitizer_leak_checks
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/leak_check_test.sh" $<TARGET_FILE:leak_probe>
                 "${PROJECT_SOURCE_DIR}/tools/sanitizers/lsan.supp")
