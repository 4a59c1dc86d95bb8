rocket_add_test(test_closed_loop_landing SOURCES test_closed_loop_landing.cpp LIBS rocket_sim_controllers)
# Envelope spread and round-off perturbations (20 closed-loop landings; on their own: ctest -R "Envelope|RoundOff").
rocket_add_test(test_envelope_landing SOURCES test_envelope_landing.cpp LIBS rocket_sim_controllers)
rocket_add_test(test_full_sqp SOURCES test_full_sqp.cpp)
rocket_add_test(test_symmetric_eigen SOURCES test_symmetric_eigen.cpp)
rocket_add_test(test_ocp_qp_builder SOURCES test_ocp_qp_builder.cpp)
