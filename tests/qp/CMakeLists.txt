# QP solver tests (firmware/qp) and the QP timing executable (built, not registered as a test).
rocket_add_test(qp_riccati_test SOURCES test_riccati.cpp)
rocket_add_test(qp_ipm_test SOURCES test_ipm.cpp)

# Zero-heap check: counts global operator new and, through the linker's --wrap, malloc/calloc/realloc.
rocket_add_test(qp_alloc_test SOURCES test_alloc.cpp)
target_link_options(qp_alloc_test PRIVATE -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc)

add_executable(qp_timing qp_timing_main.cpp)
target_link_libraries(qp_timing PRIVATE rocket_warnings rocket_firmware)
