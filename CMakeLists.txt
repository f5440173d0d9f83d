cmake_minimum_required(VERSION 3.25)
project(sdfc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SDFC_BUILD_TESTS "Build the test suite" ON)
# Binaries carried to the GPU machine must not depend on this machine's C++ runtime.
option(SDFC_STATIC_RUNTIME "Link libstdc++/libgcc statically" OFF)
# AddressSanitizer + UndefinedBehaviorSanitizer over everything (tools/test-sanitizers.sh).
# UBSan's vptr check needs RTTI that Debian's glslang is built without.
option(SDFC_SANITIZE "Build with ASan and UBSan" OFF)
# libFuzzer targets (fuzz/); needs clang. The libraries get coverage instrumentation.
option(SDFC_FUZZ "Build the libFuzzer targets" OFF)

find_package(Threads REQUIRED)          # must precede glslang (Debian's package needs it)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# A switch over an enum lists every value, with no `default:`: adding an op or
# a knob then fails to compile in every switch that must handle it.
add_compile_options(-Werror=switch)
if(SDFC_STATIC_RUNTIME)
  add_link_options(-static-libstdc++ -static-libgcc)
endif()

if(SDFC_SANITIZE)
  set(sdfc_sanitizers -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${sdfc_sanitizers})
  add_link_options(${sdfc_sanitizers})
endif()
if(SDFC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SDFC_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/EmbedFiles.cmake)

add_subdirectory(io)
add_subdirectory(shell)
add_subdirectory(shaders)
add_subdirectory(compiler)
add_subdirectory(reference)
add_subdirectory(runtime)
add_subdirectory(accuracy)
add_subdirectory(viewer)
include(cmake/Install.cmake)

if(SDFC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
if(SDFC_FUZZ)
  add_subdirectory(fuzz)
endif()
