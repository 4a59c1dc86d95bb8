# Model tests: generated derivatives, RK4 sensitivities/Hessian, physics, float vs double.
rocket_add_test(model_tests
  SOURCES
    test_continuous_derivatives.cpp
    test_rk4.cpp
    test_physics.cpp
    test_float_double.cpp
    test_trig.cpp)

