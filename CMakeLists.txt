cmake_minimum_required(VERSION 3.25)
project(rocket_mpc VERSION 0.1.0 LANGUAGES CXX)

# Build options
option(ROCKET_BUILD_HOST "Build the desktop simulator, Ipopt reference and tests" ON)
option(ROCKET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROCKET_REQUIRE_IPOPT "Fail configuration when Ipopt (host verification only) is missing" OFF)
option(ROCKET_FUZZ "Build the libFuzzer harnesses (tests/fuzz; needs clang, preset fuzz)" OFF)
option(ROCKET_BUILD_TARGETS "Build the flight target images and target-side tests (cross presets)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Warnings for project code only (third-party headers come in as SYSTEM includes).
add_library(rocket_warnings INTERFACE)
target_compile_options(rocket_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  -Wdouble-promotion -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference)

include(cmake/HostArch.cmake)

# ASan + UBSan. Of UBSan's checks, alignment and null are left out: together they put a check on every
# pointer and reference use inside Eigen's small inline functions and doubled both the compile time and the
# run time of the instrumented build (docs/ci-time.md); a null dereference still faults and ASan reports
# it, and misaligned accesses fault on the flight targets, whose tests run the same code under QEMU.
if(ROCKET_SANITIZE)
  set(ROCKET_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize=alignment,null)
  add_compile_options(${ROCKET_SANITIZE_FLAGS} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(${ROCKET_SANITIZE_FLAGS})
endif()
if(ROCKET_FUZZ)  # coverage instrumentation everywhere; the harnesses link libFuzzer (tests/fuzz)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(firmware)

if(ROCKET_BUILD_TARGETS)
  enable_testing()
  add_subdirectory(firmware/targets)
  add_subdirectory(tests/targets)
endif()

if(ROCKET_BUILD_HOST)
  # Ipopt: offline verification on the host only; it never links into firmware/.
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
  endif()
  if(TARGET PkgConfig::IPOPT)
    message(STATUS "Ipopt ${IPOPT_VERSION}: host verification enabled")
  elseif(ROCKET_REQUIRE_IPOPT)
    message(FATAL_ERROR "Ipopt not found (pkg-config ipopt); install coinor-libipopt-dev (scripts/install-deps.sh)")
  else()
    message(STATUS "Ipopt not found (pkg-config ipopt): the Ipopt reference and its tests are not built; "
                   "install coinor-libipopt-dev to enable them")
  endif()

  enable_testing()
  add_subdirectory(codegen)
  add_subdirectory(host_sim)
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
