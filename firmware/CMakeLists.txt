# Flight code: header-only templates over the scalar type and the generated dims.
# Fixed sizes, no heap, no exceptions, no RTTI, no iostream.
add_library(rocket_firmware INTERFACE)
target_include_directories(rocket_firmware INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(rocket_firmware INTERFACE Eigen3::Eigen)
target_compile_features(rocket_firmware INTERFACE cxx_std_17)
# The test-only fault hook (firmware/common/fault_hook.hpp) is compiled into the host build (its tests and
# rocketsim); the cross-compiled images leave it out.
if(NOT CMAKE_CROSSCOMPILING)
  target_compile_definitions(rocket_firmware INTERFACE ROCKET_FAULT_INJECTION=1)
else()
  # Flight images take the firmware's own sin/cos (firmware/common/trig.hpp): the same bits as their host
  # twin (rocket_pil_twin), whatever the target's C library does.
  target_compile_definitions(rocket_firmware INTERFACE ROCKET_PORTABLE_TRIG=1)
endif()
# Optimized builds force the QP's per-stage kernels and Eigen's small fixed-size kernels inline: the
# IPM's fused stage loops are large functions in which GCC otherwise leaves many of them as calls
# (measured: 1.6x slower, docs/qp-solver.md). Instrumented test builds (RelWithDebInfo + sanitizers)
# keep the defaults: forced inlining there costs minutes and gigabytes per translation unit.
set(rocket_force_inline "inline __attribute__((always_inline))")
target_compile_definitions(rocket_firmware INTERFACE
  "$<$<CONFIG:Release,MinSizeRel>:EIGEN_STRONG_INLINE=${rocket_force_inline}>"
  "$<$<CONFIG:Release,MinSizeRel>:ROCKET_QP_INLINE=${rocket_force_inline}>")
