# libFuzzer targets (-DSDFC_FUZZ=ON with clang; tools/fuzz.sh runs them).
# Each links the compiler library with -fsanitize=fuzzer; the seed corpus is
# examples/*.sdf and the dictionary is the language's documented vocabulary.
foreach(target frontend glsl spirv)
  add_executable(sdfc-fuzz-${target} ${target}_fuzzer.cpp)
  target_link_libraries(sdfc-fuzz-${target} PRIVATE sdfc_compiler)
  target_link_options(sdfc-fuzz-${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The dictionary from grammar/ at build time, so it never falls behind the language.
add_custom_command(
  OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/sdf.dict"
  COMMAND "${CMAKE_COMMAND}" -DREFERENCE=${PROJECT_SOURCE_DIR}/grammar/reference.md
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/sdf.dict -P "${CMAKE_CURRENT_SOURCE_DIR}/make_dictionary.cmake"
  DEPENDS "${PROJECT_SOURCE_DIR}/grammar/reference.md" "${CMAKE_CURRENT_SOURCE_DIR}/make_dictionary.cmake"
  COMMENT "Fuzzing dictionary from grammar/reference.md")
add_custom_target(sdfc-fuzz-dictionary ALL DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/sdf.dict")

# Every input that once broke a promise, replayed by each target (no fuzzing).
file(GLOB regression_inputs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.sdf")
if(SDFC_BUILD_TESTS AND regression_inputs)
  foreach(target frontend glsl spirv)
    add_test(NAME fuzz.${target}.regressions COMMAND sdfc-fuzz-${target} ${regression_inputs})
  endforeach()
endif()
