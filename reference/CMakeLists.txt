# The CPU reference: a double-precision evaluator and sphere tracer of the IR,
# independent of the code generator, for checking what the GPU renders.
add_library(sdfc_reference STATIC
  evaluator.cpp
  tracer.cpp
  shading.cpp
  analytic.cpp)
target_include_directories(sdfc_reference PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(sdfc_reference PUBLIC sdfc_ir PRIVATE Threads::Threads)
