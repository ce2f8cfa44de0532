#!/usr/bin/env bash
# avr_simavr.sh SOURCE_ROOT TOOL_DIR VECTORS_DIR WORK SAMPLES CONFIG...
# For each CONFIG: a warning-free avr-g++ build for the ATmega2560 (16-bit int) with the
# strict C++03 flags; then, when it fits the part (256 KB flash, 8 KB SRAM), the driver
# runs init and SAMPLES steps under simavr on the vector file's first inputs and every
# word must equal the bit-true model's. This is what catches a product that overflows a
# 16-bit int, which no host build can. A configuration that does not fit is reported with
# its sizes and fails the run (issue 3: every configuration runs under simavr), after the
# others have been tried.
set -euo pipefail
SOURCE_ROOT="$1"; tool_dir="$2"; vectors="$3"; work="$4"; samples="$5"; shift 5
source "$SOURCE_ROOT/verification/cross/scripts/cross_common.sh"
require_tool avr-g++ avr-size simavr timeout
mkdir -p "$work"
flash_bytes=262144
sram_bytes=8192
# MPO_STEP_OPS_OUT_OF_LINE (mpo_fixed.hpp): the small operations out of line, as -Os would
# have them; forced inline, the paper's Euler steps outgrow the part's 256 KB of flash. The
# arithmetic is the same, so what this run checks (16-bit int) is unchanged.
avr_flags=(-mmcu=atmega2560 -Os "${CXX03_FLAGS[@]}" -DMPO_STEP_OPS_OUT_OF_LINE -fstack-usage)

# frame SU_FILE [PATTERN [-v]]: the largest stack frame (bytes) of the functions matching
# (or, with -v, not matching) PATTERN in a -fstack-usage file.
frame() {
  grep ${3:-} -e "${2:-.}" "$1" | awk -F'\t' 'BEGIN { m = 0 } $2 + 0 > m { m = $2 + 0 } END { print m }'
}

unfit=""
for config in "$@"; do
  require_config "$config"
  start=$(now_ms)
  base="$work/$config"
  avr-g++ "${avr_flags[@]}" -I"$GENERATED" -c "$GENERATED/$config/$config.cpp" -o "$base.o"
  bash "$CROSS_DIR/scripts/vectors_to_header.sh" "$vectors/$config.vec" "$samples" "$base.inputs.h"
  # shellcheck disable=SC2046
  avr-g++ "${avr_flags[@]}" -I"$GENERATED" $(config_defines "$config") "-DMPO_VECTOR_HEADER=\"$base.inputs.h\"" \
    -c "$CROSS_DIR/driver/avr_driver.cpp" -o "$base.driver.o"
  # Stack: the step's frame, the largest helper it may call, the driver's largest frame.
  step_frame=$(frame "$base.su" '::step(')
  helper_frame=$(frame "$base.su" '::step(' -v)
  driver_frame=$(frame "$base.driver.su")
  stack=$((step_frame + helper_frame + driver_frame))
  if ! avr-g++ -mmcu=atmega2560 -Os "$base.driver.o" "$base.o" -o "$base.elf" 2> "$base.link.log"; then
    read -r text data bss _ < <(avr-size "$base.o" | tail -n 1)
    echo "DOES NOT FIT $config: the link fails (object text $text, data $data, bss $bss bytes; flash $flash_bytes):"
    grep -m 3 -i 'overflow\|error' "$base.link.log" || true
    unfit="$unfit $config"
    continue
  fi
  read -r text data bss _ < <(avr-size "$base.elf" | tail -n 1)
  flash=$((text + data))
  sram=$((data + bss + stack))
  sizes="flash $flash of $flash_bytes, SRAM $((data + bss)) static + stack estimate $stack (step $step_frame, helper $helper_frame, driver $driver_frame) = $sram of $sram_bytes"
  if [ "$flash" -gt "$flash_bytes" ] || [ "$sram" -gt "$sram_bytes" ]; then
    echo "DOES NOT FIT $config: $sizes"
    unfit="$unfit $config"
    continue
  fi
  run_simavr "$base.elf" "$base"
  verdict=$("$tool_dir/compare_vectors" "$vectors/$config.vec" "$base.out" "$samples")
  echo "$verdict under simavr [$sizes; $(($(now_ms) - start)) ms]"
done
if [ -n "$unfit" ]; then
  echo "FAIL: did not fit the ATmega2560, so not run under simavr:$unfit" >&2
  exit 1
fi
