#pragma once
// Include in exactly one translation unit of each mps2 image. The flight code never allocates, but
// Eigen's dynamic-block kernels (used by SelfAdjointEigenSolver in the exact-Hessian projection) carry a
// heap fallback branch for large temporaries that the compiler cannot prove dead. These definitions
// satisfy those references so that picolibc's allocator is never linked, and turn any call at run time
// into a fatal stop (semihosting exit code 97), which fails every test that would reach it.
// toolchain/check-no-heap.sh checks that only these definitions and only Eigen kernels are involved.

#include <cstddef>
#include <cstdlib>

extern "C" {
[[noreturn]] void rocket_heap_trap() {
  std::_Exit(97);
}
void* malloc(std::size_t) { rocket_heap_trap(); }
void free(void* p) {
  if (p != nullptr) rocket_heap_trap();
}
void* calloc(std::size_t, std::size_t) { rocket_heap_trap(); }
void* realloc(void*, std::size_t) { rocket_heap_trap(); }
}
