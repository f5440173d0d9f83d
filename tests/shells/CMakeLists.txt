# sdfr and sdfview as a user of the installed package builds them: their own
# CMakeLists (runtime/, viewer/, with io/ and shell/) over find_package(sdfc)
# alone. The compiler's stages are nowhere on the include path, so a shell
# that reaches past <sdfc/sdfc.h> (and shaders/interface.h, the push-constant
# layout every dispatcher shares) does not build here. Run by
# tools/test-consumer.sh:
#
#   cmake -S tests/shells -B shells-build -G Ninja -DCMAKE_PREFIX_PATH=<sdfc's install prefix>
cmake_minimum_required(VERSION 3.25)
project(sdfc_shells_from_package LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(SDFC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(sdfc 0.1 CONFIG REQUIRED)

# The two names the shells link in the project's own build, here from the package.
add_library(sdfc_api INTERFACE)
target_link_libraries(sdfc_api INTERFACE sdfc::compiler)
add_library(sdfc_shader_files INTERFACE)
target_include_directories(sdfc_shader_files INTERFACE "${SDFC_SOURCE_DIR}/shaders")  # interface.h

add_subdirectory("${SDFC_SOURCE_DIR}/io" io)
add_subdirectory("${SDFC_SOURCE_DIR}/shell" shell)
add_subdirectory("${SDFC_SOURCE_DIR}/runtime" runtime)
add_subdirectory("${SDFC_SOURCE_DIR}/viewer" viewer)
