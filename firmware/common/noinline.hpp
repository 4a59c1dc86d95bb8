#pragma once
// ROCKET_NOINLINE keeps a function out of line. It marks the entry points of the controller and solver
// templates (FlightController, SqpSolver, OcpQpIpm): for an explicit instantiation declaration
// (`extern template class ...`, host_sim/instances/) GCC then compiles none of the instantiation in the
// translation units that only call it; without the attribute it still compiles every called member as an
// inlining candidate. Costs one call per entry (per tick, per solve).
#if defined(__GNUC__)
#define ROCKET_NOINLINE __attribute__((noinline))
#else
#define ROCKET_NOINLINE
#endif
