# Instruction set of the host build (simulator, benchmarks, tests, which run on the machine that
# builds them). The flight targets set their own flags in toolchain/ and are not affected.
#
#   ROCKET_HOST_ARCH=auto      x86-64-v3 (AVX2, BMI2; FMA left unused) when this CPU has it, else the compiler default
#   ROCKET_HOST_ARCH=default   the compiler default (x86-64: SSE2), for binaries that must run elsewhere
#   ROCKET_HOST_ARCH=<value>   passed as -march=<value>
#
# Floating-point contraction stays off in every host build: a fused multiply-add would change
# results with the instruction set (and break the bit-for-bit comparisons of the RK4 code paths and
# of the PIL twin), while measured it brought no speed (docs/performance.md, "Build").
set(ROCKET_HOST_ARCH "auto" CACHE STRING "Host -march: auto, default, or a -march value")

if(CMAKE_CROSSCOMPILING OR NOT ROCKET_BUILD_HOST)
  return()
endif()

add_compile_options(-ffp-contract=off)

set(rocket_host_march "")
if(ROCKET_HOST_ARCH STREQUAL "auto")
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
    # Run, not only compile: the question is whether this CPU executes x86-64-v3 code.
    set(rocket_probe "${CMAKE_BINARY_DIR}/CMakeFiles/rocket_host_arch_probe.cpp")
    file(WRITE "${rocket_probe}"
         "int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }\n")
    try_run(rocket_probe_run rocket_probe_compiled "${CMAKE_BINARY_DIR}/CMakeFiles/rocket_host_arch_probe"
            "${rocket_probe}")
    if(rocket_probe_compiled AND rocket_probe_run EQUAL 0)
      set(rocket_host_march "x86-64-v3")
    endif()
  endif()
elseif(NOT ROCKET_HOST_ARCH STREQUAL "default")
  set(rocket_host_march "${ROCKET_HOST_ARCH}")
endif()

if(rocket_host_march)
  add_compile_options(-march=${rocket_host_march})
  message(STATUS "Host instruction set: -march=${rocket_host_march} (ROCKET_HOST_ARCH=${ROCKET_HOST_ARCH})")
else()
  message(STATUS "Host instruction set: compiler default (ROCKET_HOST_ARCH=${ROCKET_HOST_ARCH})")
endif()
