# Shared part of the bare-metal Cortex-M toolchain files (arm-none-eabi-gcc + picolibc, semihosting).
# Included by cortex-m7.cmake and cortex-m4f.cmake after they set ROCKET_ARM_CPU_FLAGS, ROCKET_QEMU_MACHINE
# and the memory layout (ROCKET_FLASH_*, ROCKET_RAM_*, ROCKET_STACK_SIZE).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)  # no semihosting crt0 needed to probe the compiler

# -ffp-contract=off: no FMA contraction, so results track the host reference build operation by operation.
# -fno-math-errno: sqrt stays an inline VSQRT.
# -fno-tree-loop-distribute-patterns: copy and fill loops stay inline instead of becoming memcpy/memmove/
# memset calls. picolibc's string functions in this toolchain are the size-optimized byte loops (about 2000
# instructions to move one 8 x 8 double matrix); with them, 26 % of the instructions of an M7 control tick
# were spent in memmove, memcpy and memset (docs/targets.md, "The tick budget").
set(_rocket_common "${ROCKET_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-math-errno \
-fno-tree-loop-distribute-patterns")
set(CMAKE_C_FLAGS_INIT "${_rocket_common}")
set(CMAKE_CXX_FLAGS_INIT "${_rocket_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
# picolibc: its own crt0 (vector table, .data/.bss init, FPU enable) and linker script; semihosting for
# stdout and the exit code. The memory layout is passed as symbols to picolibc's linker script.
# Release builds use CMake's default -O3 -DNDEBUG: the level of the instruction counts and footprint
# reported in docs/targets.md.
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "--specs=picolibcpp.specs --oslib=semihost --crt0=semihost -Wl,--gc-sections \
-Wl,--defsym=__flash=${ROCKET_FLASH_ORIGIN} -Wl,--defsym=__flash_size=${ROCKET_FLASH_SIZE} \
-Wl,--defsym=__ram=${ROCKET_RAM_ORIGIN} -Wl,--defsym=__ram_size=${ROCKET_RAM_SIZE} \
-Wl,--defsym=__stack_size=${ROCKET_STACK_SIZE}")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)  # Eigen3Config.cmake of the host (header-only)
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen 3 package (header-only, taken from the host)")

# ctest runs target programs through QEMU with semihosting (exit code = the program's).
set(CMAKE_CROSSCOMPILING_EMULATOR "${CMAKE_CURRENT_LIST_DIR}/qemu-mps2-run.sh;${ROCKET_QEMU_MACHINE}")
set(ROCKET_TARGET_BOARD mps2 CACHE STRING "board support in firmware/targets/")
