#!/usr/bin/env bash
# mutation.sh SOURCE_ROOT TOOL_DIR VECTORS_DIR WORK CONFIG
# Issue 3's "one changed constant" mutant: a copy of CONFIG's generated .cpp in WORK with
# exactly one literal changed, the first non-zero static_cast<int32_t>(NL) word in the body
# of step() (computed on every step, so the log exercises it), raised by 0.1 %. The
# unchanged copy must match the bit-true vectors and the mutant must not: this test passes
# only when compare_vectors reports the mismatch and names a state or output signal.
set -euo pipefail
SOURCE_ROOT="$1"; tool_dir="$2"; vectors="$3"; work="$4"; config="$5"
source "$SOURCE_ROOT/verification/cross/scripts/cross_common.sh"
cxx="${HOST_CXX:-g++}"
require_tool "$cxx"
require_config "$config"
mkdir -p "$work/original/$config" "$work/mutant/$config"
source_file="$GENERATED/$config/$config.cpp"
cp "$source_file" "$GENERATED/$config/$config.hpp" "$work/original/$config/"
cp "$source_file" "$GENERATED/$config/$config.hpp" "$work/mutant/$config/"
ln -sfn "$GENERATED/common" "$work/original/common"
ln -sfn "$GENERATED/common" "$work/mutant/common"

# The line and literal to change: first non-zero int32 literal after "void step(", not a
# clamp's bound (the inputs' saturation into their declared ranges comes first, and on a
# log inside those ranges its bounds never act).
read -r line literal < <(awk '
  /^void step\(/ { in_step = 1 }
  in_step && !/clamp_q\(/ && match($0, /static_cast<int32_t>\(-?[1-9][0-9]*L\)/) {
    print NR, substr($0, RSTART + 21, RLENGTH - 23); exit
  }' "$source_file")
if [ -z "${literal:-}" ]; then
  echo "FAIL: no non-zero static_cast<int32_t>(NL) literal in step() of $source_file" >&2
  exit 1
fi
mutated=$((literal + literal / 1000))
awk -v n="$line" -v from="static_cast<int32_t>(${literal}L)" -v to="static_cast<int32_t>(${mutated}L)" \
  'NR == n { i = index($0, from); $0 = substr($0, 1, i - 1) to substr($0, i + length(from)) } { print }' \
  "$source_file" > "$work/mutant/$config/$config.cpp"
changed=$(diff "$source_file" "$work/mutant/$config/$config.cpp" | grep -c '^>' || true)
if [ "$changed" -ne 1 ]; then
  echo "FAIL: the mutant differs from $config.cpp in $changed lines, exactly 1 wanted" >&2
  exit 1
fi
echo "mutant: $config.cpp line $line, ${literal}L -> ${mutated}L:"
diff "$source_file" "$work/mutant/$config/$config.cpp" | grep '^[<>]' | cut -c1-160 || true

# build_and_compare VARIANT: the variant's copy with the host driver; compare_vectors' status.
build_and_compare() {
  local dir="$work/$1"
  "$cxx" -O0 "${CXX03_FLAGS[@]}" -I"$dir" -c "$dir/$config/$config.cpp" -o "$dir/$config.o"
  # shellcheck disable=SC2046
  "$cxx" -O0 "${CXX03_FLAGS[@]}" -I"$dir" $(config_defines "$config") "$CROSS_DIR/driver/host_driver.cpp" "$dir/$config.o" -o "$dir/driver"
  "$dir/driver" "$vectors/$config.vec" > "$dir/driver.out"
  local status=0
  "$tool_dir/compare_vectors" "$vectors/$config.vec" "$dir/driver.out" > "$dir/compare.log" 2>&1 || status=$?
  cat "$dir/compare.log"
  return "$status"
}

build_and_compare original || { echo "FAIL: the unchanged copy does not match; the mutant would prove nothing" >&2; exit 1; }
status=0
build_and_compare mutant || status=$?
if [ "$status" -ne 1 ]; then
  echo "FAIL: the mutant was not caught (compare_vectors exit $status, 1 = mismatch wanted)" >&2
  exit 1
fi
if ! grep -Eq "^MISMATCH $config, (after init|sample [0-9]+), (state|output) [a-z_0-9]+: " "$work/mutant/compare.log"; then
  echo "FAIL: the mismatch report does not name configuration, sample and signal" >&2
  exit 1
fi
echo "OK: the changed constant is caught and the signal named"
