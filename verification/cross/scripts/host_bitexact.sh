#!/usr/bin/env bash
# host_bitexact.sh SOURCE_ROOT TOOL_DIR VECTORS_DIR WORK CXX OPT CONFIG...
# Builds each CONFIG and the host driver with CXX OPT (one or more flags, space-separated:
# "-O2 -include .../c28x_intrinsics_emulated.hpp" builds the C28x path) and the strict C++03 flags, replays
# the vector file's inputs and requires every state and output word after init and every
# step to equal the bit-true model's (compare_vectors names the first mismatch).
set -euo pipefail
SOURCE_ROOT="$1"; tool_dir="$2"; vectors="$3"; work="$4"; cxx="$5"; opt="$6"; shift 6
source "$SOURCE_ROOT/verification/cross/scripts/cross_common.sh"
require_tool "$cxx"
read -r -a opt_flags <<< "$opt"
mkdir -p "$work"
for config in "$@"; do
  require_config "$config"
  start=$(now_ms)
  exe="$work/$config"
  "$cxx" "${opt_flags[@]}" "${CXX03_FLAGS[@]}" -I"$GENERATED" -c "$GENERATED/$config/$config.cpp" -o "$exe.o"
  # shellcheck disable=SC2046
  "$cxx" "${opt_flags[@]}" "${CXX03_FLAGS[@]}" -I"$GENERATED" $(config_defines "$config") \
    "$CROSS_DIR/driver/host_driver.cpp" "$exe.o" -o "$exe"
  built=$(now_ms)
  "$exe" "$vectors/$config.vec" > "$exe.out"
  verdict=$("$tool_dir/compare_vectors" "$vectors/$config.vec" "$exe.out")
  echo "$verdict [$cxx $opt: build $((built - start)) ms, run and compare $(($(now_ms) - built)) ms]"
done
