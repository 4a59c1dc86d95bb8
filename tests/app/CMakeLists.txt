rocket_add_test(test_flight_controller SOURCES test_flight_controller.cpp LIBS rocket_test_alloc_counter rocket_landing_f64)
# Fault injection (docs/faults.md): measurement, solver and timing faults through the flight controller.
rocket_add_test(test_fault_injection SOURCES test_fault_injection.cpp LIBS rocket_landing_f64 COST 20)
