#!/usr/bin/env bash
# Fails when a target program references heap, exception or RTTI machinery.
# Usage: check-no-heap.sh OBJDUMP NM ELF OBJECT...
#  - the linked ELF (bare metal) must contain no allocator back end (sbrk, picolibc/newlib malloc
#    internals), no operator new/delete, no exception or RTTI machinery; malloc/free, if present, must be
#    the trapping definitions of firmware/targets/mps2/heap_trap.hpp;
#  - in the program's own objects, every call to malloc/free/calloc/realloc must sit inside an Eigen
#    kernel (its stack-temporary fallback for large sizes, never taken at the fixed sizes used), never in
#    project code; operator new/delete, exceptions and RTTI are not referenced at all.
# With ELF "-" (a Linux program, whose static libc has its own malloc) only the objects are checked.
set -euo pipefail
objdump=$1; nm_tool=$2; elf=$3; shift 3
fail=0
never='^(_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_allocate_exception|__cxa_throw|__cxa_begin_catch|__cxa_rethrow|__gxx_personality_v0|_Unwind_Resume|_Unwind_RaiseException|__dynamic_cast|_ZTI.*|_ZTS.*)$'
if [ "$elf" != "-" ]; then
  syms=$("$nm_tool" "$elf" | awk '{print $NF}')
  bad=$(printf '%s\n' "$syms" | grep -E "$never|^(_?sbrk|__malloc_.*|_malloc_r|_free_r|__libc_malloc)$" | sort -u || true)
  if [ -n "$bad" ]; then echo "FAIL forbidden symbols in $(basename "$elf"):"; printf '  %s\n' $bad; fail=1; fi
  if printf '%s\n' "$syms" | grep -qx malloc && ! printf '%s\n' "$syms" | grep -qx rocket_heap_trap; then
    echo "FAIL $(basename "$elf"): malloc is linked and is not the heap trap"; fail=1
  fi
fi
undef=$("$nm_tool" -u "$@" | awk 'NF {print $NF}' | sort -u)
bad=$(printf '%s\n' "$undef" | grep -E "$never" || true)
if [ -n "$bad" ]; then echo "FAIL objects reference:"; printf '  %s\n' $bad; fail=1; fi
# Enclosing function of every call to the C allocator.
sites=$("$objdump" -drC "$@" | awk '
  /^[0-9a-f]+ <.*>:$/ { fn = substr($0, index($0, "<") + 1); sub(/>:$/, "", fn) }
  /R_(ARM|AARCH64)_[A-Z0-9_]+[ \t]+(malloc|free|calloc|realloc)$/ { print fn }' | sort | uniq -c)
if [ -n "$sites" ]; then
  outside=$(printf '%s\n' "$sites" | grep -vE '^ *[0-9]+ (void |bool |[A-Za-z_:<>]+ )?Eigen::' || true)
  if [ -n "$outside" ]; then echo "FAIL allocator calls outside Eigen kernels:"; printf '%s\n' "$outside"; fail=1; fi
  echo "note: allocator references inside Eigen kernels (large-temporary fallback, trapped at run time): $(printf '%s\n' "$sites" | wc -l) function(s)"
fi
if [ $fail -ne 0 ]; then echo "0 passed, 1 failed"; exit 1; fi
echo "no heap/exception/RTTI use in ${elf/#-/objects}"
