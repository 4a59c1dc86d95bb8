# Ipopt reference solution and `rocketsim verify` (host only; built only when pkg-config finds Ipopt).
if(NOT TARGET rocket_verify)
  message(STATUS "tests/ipopt: Ipopt not found, the Ipopt reference tests are not built")
  # Not silently missing: CTest reports them as "Skipped" (CI requires Ipopt: ROCKET_REQUIRE_IPOPT).
  foreach(name ipopt_reference_tests ipopt_cli_tests fuel_optimal_tests optimal_cli_tests)
    add_test(NAME ${name} COMMAND "${CMAKE_COMMAND}" -E echo
             "SKIPPED: Ipopt not found at configure time (apt-get install coinor-libipopt-dev)")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endforeach()
  return()
endif()

rocket_add_test(test_ipopt_reference SOURCES test_ipopt_reference.cpp LIBS rocket_verify PkgConfig::IPOPT COST 25)

rocket_add_test(test_ipopt_cli SOURCES test_ipopt_cli.cpp LIBS rocket_sim COST 20)
target_compile_definitions(test_ipopt_cli PRIVATE ROCKETSIM_PATH="$<TARGET_FILE:rocketsim>")
add_dependencies(test_ipopt_cli rocketsim)

# `rocketsim optimal`: the fuel-optimal NLP (free final time) and the command
rocket_add_test(test_fuel_optimal SOURCES test_fuel_optimal.cpp LIBS rocket_ipopt PkgConfig::IPOPT COST 20)

rocket_add_test(test_optimal_cli SOURCES test_optimal_cli.cpp LIBS rocket_sim COST 15)
target_compile_definitions(test_optimal_cli PRIVATE ROCKETSIM_PATH="$<TARGET_FILE:rocketsim>")
add_dependencies(test_optimal_cli rocketsim)
