#pragma once
// Heap-use counter for the heap-free tests. Linking `rocket_test_alloc_counter` replaces the global
// operator new / delete of the test binary and wraps malloc, calloc and realloc (linker --wrap, set
// by the library's interface), so that every allocation of the process is counted.
#include <Eigen/Core>  // users define EIGEN_RUNTIME_NO_MALLOC before including Eigen

namespace rocket::test {

// Allocations made by this process so far (operator new, new[], malloc, calloc, realloc).
long allocation_count();

// Runs f with Eigen's runtime allocation check armed and returns the number of allocations it made.
template <typename F>
long allocations_during(F&& f) {
  const long before = allocation_count();
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(false);
#endif
  f();
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(true);
#endif
  return allocation_count() - before;
}

}  // namespace rocket::test
