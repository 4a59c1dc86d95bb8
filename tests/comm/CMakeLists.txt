rocket_add_test(test_comm SOURCES test_frame_codec.cpp)
# Link faults against the target's flight loop, built for the Linux board around the compiled-once controller.
rocket_add_test(test_pil_link_faults SOURCES test_pil_link_faults.cpp LIBS rocket_landing_f64)
target_compile_definitions(test_pil_link_faults PRIVATE ROCKET_TARGET_BOARD_LINUX)
# The host end of PIL against a scripted target: missing replies, a lost link (host_sim/pil/pil_controller.cpp).
rocket_add_test(test_pil_host_replies SOURCES test_pil_host_replies.cpp
                ${PROJECT_SOURCE_DIR}/host_sim/pil/pil_controller.cpp LIBS rocket_sim)
# The host end of the target's fault-scenario report, against a stand-in emulator.
rocket_add_test(test_target_fault_scenarios SOURCES test_target_fault_scenarios.cpp
                ${PROJECT_SOURCE_DIR}/host_sim/pil/target_fault_scenarios.cpp)
