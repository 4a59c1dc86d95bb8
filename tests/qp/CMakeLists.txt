# QP solver tests (firmware/qp) and the QP timing executable.
rocket_add_test(qp_riccati_test SOURCES test_riccati.cpp)
rocket_add_test(qp_ipm_test SOURCES test_ipm.cpp)
