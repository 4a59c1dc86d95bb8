# Cortex-M4F with the single-precision FPU (FPv4-SP-D16), bare metal, picolibc; runs on QEMU's mps2-an386.
# Only the float instantiation belongs here (double is software-emulated on this core).
# QEMU's AN386 model: 4 MiB at 0x0 (code), 4 MiB at 0x20000000 (data).
set(ROCKET_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(ROCKET_QEMU_MACHINE mps2-an386)
set(ROCKET_FLASH_ORIGIN 0x00000000)
set(ROCKET_FLASH_SIZE 0x00400000)
set(ROCKET_RAM_ORIGIN 0x20000000)
set(ROCKET_RAM_SIZE 0x00400000)
set(ROCKET_STACK_SIZE 0x00010000)
set(ROCKET_TARGET_NAME cortex-m4f CACHE STRING "flight target name")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
