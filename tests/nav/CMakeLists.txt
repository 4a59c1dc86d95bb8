# The navigation filter (firmware/nav/) and the detectability argument of docs/estimation.md.
rocket_add_test(test_navigation_filter SOURCES test_navigation_filter.cpp LIBS rocket_test_alloc_counter COST 2)
rocket_add_test(test_detectability SOURCES test_detectability.cpp)
rocket_add_test(test_steady_state SOURCES test_steady_state.cpp)
