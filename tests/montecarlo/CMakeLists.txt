# Monte Carlo campaigns (host_sim/montecarlo/, rocketsim montecarlo).
set(_tiny_campaign ${CMAKE_CURRENT_SOURCE_DIR}/tiny_campaign.toml)
rocket_add_test(test_montecarlo SOURCES test_campaign.cpp LIBS rocket_montecarlo COST 10)
target_compile_definitions(test_montecarlo PRIVATE ROCKET_TINY_CAMPAIGN="${_tiny_campaign}")

# Shards through GNU parallel (Debian `parallel`), merge, refusal of mismatched shards, replay.
find_program(ROCKET_GNU_PARALLEL parallel)
if(ROCKET_GNU_PARALLEL)
  add_test(NAME montecarlo_shards_parallel
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shards_parallel.sh $<TARGET_FILE:rocketsim> ${_tiny_campaign}
                   ${CMAKE_CURRENT_BINARY_DIR}/shards_parallel)
  set_tests_properties(montecarlo_shards_parallel PROPERTIES TIMEOUT 900 COST 20)
else()
  add_test(NAME montecarlo_shards_parallel COMMAND "${CMAKE_COMMAND}" -E echo
           "SKIPPED: GNU parallel not found (Debian package parallel)")
  set_tests_properties(montecarlo_shards_parallel PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
