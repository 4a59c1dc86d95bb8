rocket_add_test(test_closed_loop_landing SOURCES test_closed_loop_landing.cpp LIBS rocket_sim_controllers COST 40)
# Envelope spread and round-off perturbations (20 closed-loop landings; on their own: ctest -R "Envelope|RoundOff").
# In a sanitizer build they fly the controller compiled without the sanitizers (host_sim/CMakeLists.txt):
# 20 landings are 20 times the same code, which the sanitized closed-loop tests cover.
rocket_add_test(test_envelope_landing SOURCES test_envelope_landing.cpp LIBS rocket_sim_controllers COST 40)
if(ROCKET_SANITIZE)
  target_sources(test_envelope_landing PRIVATE $<TARGET_OBJECTS:rocket_landing_f64_unsanitized>)
endif()
rocket_add_test(test_full_sqp SOURCES test_full_sqp.cpp LIBS rocket_landing_f64 COST 50)
rocket_add_test(test_advanced_step SOURCES test_advanced_step.cpp LIBS rocket_landing_f64 COST 5)
rocket_add_test(test_rti_refinement SOURCES test_rti_refinement.cpp LIBS rocket_landing_f64 COST 5)
rocket_add_test(test_symmetric_eigen SOURCES test_symmetric_eigen.cpp)
rocket_add_test(test_ocp_kkt SOURCES test_ocp_kkt.cpp)
rocket_add_test(test_ocp_qp_builder SOURCES test_ocp_qp_builder.cpp test_ocp_model.cpp)

