#!/usr/bin/env bash
# Prints text/data/bss of a target ELF and fails when flash (text + data) or RAM (data + bss) exceed
# their budgets [bytes]. Usage: check-footprint.sh SIZE_TOOL FILE.elf FLASH_BUDGET RAM_BUDGET
set -euo pipefail
size_tool=$1; elf=$2; flash_budget=$3; ram_budget=$4
read -r text data bss _ < <("$size_tool" -B "$elf" | tail -1)
flash=$((text + data)); ram=$((data + bss))
echo "$(basename "$elf"): text $text data $data bss $bss -> flash $flash / $flash_budget, RAM $ram / $ram_budget"
[ "$flash" -le "$flash_budget" ] && [ "$ram" -le "$ram_budget" ]
