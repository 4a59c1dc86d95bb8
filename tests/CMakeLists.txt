# GoogleTest suites, one folder per area, run by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# rocket_add_test(NAME SOURCES a.cpp b.cpp [LIBS lib...] [COST C])
# COST: CTest's scheduling weight of each test of the binary (default 0). A fresh build has no timing
# history, so without it the long closed-loop tests would start last and leave one core idle at the end of
# `ctest -j2`; C is roughly the test's seconds in the sanitizer build (docs/ci-time.md).
function(rocket_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 0)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE rocket_warnings rocket_firmware GTest::gtest GTest::gtest_main ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 COST ${ARG_COST})
endfunction()

# Allocation counter of the heap-free tests (replaces operator new/delete, wraps the malloc family).
add_library(rocket_test_alloc_counter STATIC support/alloc_counter.cpp)
target_link_libraries(rocket_test_alloc_counter PUBLIC rocket_firmware PRIVATE rocket_warnings)
target_link_options(rocket_test_alloc_counter INTERFACE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)

if(ROCKET_FUZZ)  # the fuzz preset builds the harnesses only (scripts/fuzz.sh)
  add_subdirectory(fuzz)
  return()
endif()

foreach(area model qp mpc nav app sim montecarlo codegen ipopt comm scripts)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
