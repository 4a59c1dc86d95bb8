# Cortex-M7 with the double-precision FPU (FPv5-D16), bare metal, picolibc; runs on QEMU's mps2-an500.
# QEMU's AN500 model: 4 MiB ZBT SSRAM1 at 0x0 (code, as flash), 4 MiB SSRAM2/3 at 0x20000000 (data).
set(ROCKET_ARM_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(ROCKET_QEMU_MACHINE mps2-an500)
set(ROCKET_FLASH_ORIGIN 0x00000000)
set(ROCKET_FLASH_SIZE 0x00400000)
set(ROCKET_RAM_ORIGIN 0x20000000)
set(ROCKET_RAM_SIZE 0x00400000)
set(ROCKET_STACK_SIZE 0x00010000)  # 64 KiB; the measured worst case is in docs/targets.md
set(ROCKET_TARGET_NAME cortex-m7 CACHE STRING "flight target name")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
