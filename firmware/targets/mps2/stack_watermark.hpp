#pragma once
// Stack high-water mark of the mps2 images: paint the unused stack (the __stack_size bytes below
// __stack, the initial stack pointer; both from the linker) with a pattern at start-up, later find the
// deepest overwritten word.

#include <cstdint>

extern "C" {
extern std::uint32_t __stack[];    // initial stack pointer (top), linker script
extern char __stack_size[];        // absolute symbol: its address is the stack size (--defsym)
}

namespace rocket::targets::mps2 {

inline constexpr std::uint32_t kStackPaint = 0x5AC3A55CU;

inline std::uintptr_t stack_top() { return reinterpret_cast<std::uintptr_t>(__stack); }
inline std::uintptr_t stack_bottom() { return stack_top() - reinterpret_cast<std::uintptr_t>(__stack_size); }

// Paints from the bottom of the stack up to 256 bytes below this function's own frame. Not inlined, so
// that its frame lies below every frame of its caller (nothing live is painted).
[[gnu::noinline]] inline void paint_stack() {
  volatile std::uint32_t here = 0U;
  const std::uintptr_t limit = reinterpret_cast<std::uintptr_t>(&here) - 256U;
  for (std::uintptr_t a = stack_bottom(); a < limit; a += 4U) *reinterpret_cast<volatile std::uint32_t*>(a) = kStackPaint;
}

// [bytes] deepest stack use since paint_stack().
inline std::uint32_t stack_used_bytes() {
  std::uintptr_t a = stack_bottom();
  while (a < stack_top() && *reinterpret_cast<const volatile std::uint32_t*>(a) == kStackPaint) a += 4U;
  return static_cast<std::uint32_t>(stack_top() - a);
}

// [bytes] size of the stack region.
inline std::uint32_t stack_size_bytes() { return static_cast<std::uint32_t>(stack_top() - stack_bottom()); }

}  // namespace rocket::targets::mps2
