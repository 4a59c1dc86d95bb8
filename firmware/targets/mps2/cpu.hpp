#pragma once
// Cortex-M core setup for the mps2 images: FPU mode, interrupt masking, wait-for-interrupt.
// picolibc's crt0 already enables CP10/CP11 (the FPU) before main().

#include <cstdint>

namespace rocket::targets::mps2 {

// Flush-to-zero: subnormal operands and results become zero. A subnormal operation is a slow path on
// some cores and the controller's values are never meaningfully that small.
inline void enable_flush_to_zero() {
  std::uint32_t fpscr = 0U;
  __asm__ volatile("vmrs %0, fpscr" : "=r"(fpscr));
  fpscr |= (1U << 24);  // FPSCR.FZ
  __asm__ volatile("vmsr fpscr, %0" : : "r"(fpscr) : "memory");
}

// PRIMASK set: interrupts stay pending instead of being taken, but still end a WFI (no handlers needed).
inline void mask_interrupts() { __asm__ volatile("cpsid i" : : : "memory"); }
inline void wait_for_interrupt() { __asm__ volatile("wfi" : : : "memory"); }

inline constexpr std::uint32_t kNvicIser0 = 0xE000E100U;  // interrupt set-enable
inline constexpr std::uint32_t kNvicIcpr0 = 0xE000E280U;  // interrupt clear-pending

inline void nvic_enable(unsigned irq) {
  *reinterpret_cast<volatile std::uint32_t*>(kNvicIser0 + 4U * (irq / 32U)) = 1U << (irq % 32U);
}
inline void nvic_clear_pending(unsigned irq) {
  *reinterpret_cast<volatile std::uint32_t*>(kNvicIcpr0 + 4U * (irq / 32U)) = 1U << (irq % 32U);
}

}  // namespace rocket::targets::mps2
