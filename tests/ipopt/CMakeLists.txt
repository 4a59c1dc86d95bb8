# Ipopt reference solution and `rocketsim verify` (host only; built only when pkg-config finds Ipopt).
if(NOT TARGET rocket_verify)
  message(STATUS "tests/ipopt: Ipopt not found, the Ipopt reference tests are not built")
  return()
endif()

rocket_add_test(test_ipopt_reference SOURCES test_ipopt_reference.cpp LIBS rocket_verify PkgConfig::IPOPT COST 25)

rocket_add_test(test_ipopt_cli SOURCES test_ipopt_cli.cpp LIBS rocket_sim COST 20)
target_compile_definitions(test_ipopt_cli PRIVATE ROCKETSIM_PATH="$<TARGET_FILE:rocketsim>")
add_dependencies(test_ipopt_cli rocketsim)
