# GoogleTest suites, one folder per area, run by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# rocket_add_test(NAME SOURCES a.cpp b.cpp [LIBS lib...])
function(rocket_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE rocket_warnings rocket_firmware GTest::gtest GTest::gtest_main ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

# Allocation counter of the heap-free tests (replaces operator new/delete, wraps the malloc family).
add_library(rocket_test_alloc_counter STATIC support/alloc_counter.cpp)
target_link_libraries(rocket_test_alloc_counter PUBLIC rocket_firmware PRIVATE rocket_warnings)
target_link_options(rocket_test_alloc_counter INTERFACE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)

foreach(area model qp mpc app sim codegen ipopt comm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
