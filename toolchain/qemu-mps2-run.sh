#!/usr/bin/env bash
# Runs a bare-metal ELF on a QEMU mps2 board with semihosting; the program's exit code becomes ours.
# Usage: qemu-mps2-run.sh MACHINE APP.elf [ARG...]   (arguments travel as semihosting arguments)
# Env: ROCKET_QEMU_ICOUNT=1 adds -icount shift=0 (virtual time = instructions: repeatable timer counts).
set -euo pipefail
machine=$1; elf=$2; shift 2
semi="enable=on,target=native,arg=$(basename "$elf")"
for a in "$@"; do semi+=",arg=$a"; done
icount=()
if [ "${ROCKET_QEMU_ICOUNT:-1}" = 1 ]; then icount=(-icount shift=0); fi
exec qemu-system-arm -M "$machine" -nographic -monitor none -serial none "${icount[@]}" \
  -semihosting-config "$semi" -kernel "$elf"
