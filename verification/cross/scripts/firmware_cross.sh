#!/usr/bin/env bash
# firmware_cross.sh SOURCE_ROOT WORK
# The firmware sources (target/, without tests/, fuzz/ and the chip-only f28335/; then the
# chip's start-up with the loop instantiated for one configuration) built by
# the proxies of DESIGN.md 6 with the strict C++03 flags, warnings as errors:
#   avr-g++ for the ATmega2560, whose int is 16 bits like the C28x's, so -Wconversion sees
#     every narrowing a 32-bit host hides;
#   arm-none-eabi-g++ for a soft-float Cortex-M3, all objects linked into one relocatable
#     object whose undefined symbols must be the HAL's calls (the chip's or the host's
#     target/hal/hal.hpp and cpu.hpp), integer helpers and memcpy/memset: no float helper, allocator,
#     libm or C++ run-time call.
# Sizes (text, data, bss of the linked object) are printed, not asserted.
set -euo pipefail
SOURCE_ROOT="$1"; work="$2"
source "$SOURCE_ROOT/verification/cross/scripts/cross_common.sh"
require_tool avr-g++ arm-none-eabi-g++ arm-none-eabi-nm arm-none-eabi-size
rm -rf "$work" && mkdir -p "$work/avr" "$work/arm"
mapfile -t sources < <(cd "$SOURCE_ROOT" && find target -name '*.cpp' -not -path 'target/tests/*' \
  -not -path 'target/fuzz/*' -not -path 'target/f28335/*' | sort)
[ "${#sources[@]}" -gt 0 ] || { echo "FAIL: no firmware sources under target/" >&2; exit 1; }
arm_objects=()
for src in "${sources[@]}"; do
  name="$(echo "$src" | tr '/' '_' | sed 's/\.cpp$//')"
  avr-g++ -mmcu=atmega2560 -Os "${CXX03_FLAGS[@]}" -I"$SOURCE_ROOT" -c "$SOURCE_ROOT/$src" -o "$work/avr/$name.o"
  arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb -mfloat-abi=soft -ffreestanding -fno-exceptions -fno-rtti -O2 \
    "${CXX03_FLAGS[@]}" -I"$SOURCE_ROOT" -c "$SOURCE_ROOT/$src" -o "$work/arm/$name.o"
  arm_objects+=("$work/arm/$name.o")
done
# The chip's start-up and board code with the loop instantiated for one configuration, and
# that configuration's generated step: the template code of target/loop/ compiled too.
config=mpo_quat_uav_tuned
for src in target/f28335/main_f28335.cpp "generated/$config/$config.cpp"; do
  name="$(echo "$src" | tr '/' '_' | sed 's/\.cpp$//')"
  defines=(-DMPO_CONFIG="$config" "-DMPO_CONFIG_HEADER=\"$config/$config.hpp\"")
  avr-g++ -mmcu=atmega2560 -Os "${CXX03_FLAGS[@]}" -I"$SOURCE_ROOT" -I"$GENERATED" "${defines[@]}" \
    -c "$SOURCE_ROOT/$src" -o "$work/avr/$name.o"
  arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb -mfloat-abi=soft -ffreestanding -fno-exceptions -fno-rtti -O2 \
    "${CXX03_FLAGS[@]}" -I"$SOURCE_ROOT" -I"$GENERATED" "${defines[@]}" -c "$SOURCE_ROOT/$src" -o "$work/arm/$name.o"
  arm_objects+=("$work/arm/$name.o")
done
arm-none-eabi-g++ -mcpu=cortex-m3 -mthumb -nostdlib -r "${arm_objects[@]}" -o "$work/firmware.arm.o"
arm-none-eabi-nm -u "$work/firmware.arm.o" | awk '{print $NF}' | sort -u > "$work/undefined.txt"
allowed_re='^(__aeabi_(ldivmod|uldivmod|lmul|llsl|llsr|lasr|lcmp|ulcmp|idiv|uidiv|idivmod|uidivmod|memcpy[48]?|memset[48]?|memclr[48]?)|memcpy|memset|_ZN6mpo_fw3hal[0-9]+(read16|write16|eallow|edis|delay_us|disable_interrupts|clear_cpu_interrupts|copy_ramfuncs|run_from_ram|flash_pipeline_settle|default_isr_address)E.*)$'
bad="$(grep -Ev "$allowed_re" "$work/undefined.txt" || true)"
echo "firmware sources: ${#sources[@]} (avr-g++ and arm-none-eabi-g++, strict C++03, no warnings)"
echo "undefined symbols: $(tr '\n' ' ' < "$work/undefined.txt")"
arm-none-eabi-size "$work/firmware.arm.o"
if [ -n "$bad" ]; then
  echo "FAIL: symbols outside the allow-list (float helper, allocator, libm or other): $(echo "$bad" | tr '\n' ' ')" >&2
  exit 1
fi
echo "OK: only the HAL and integer / memory helpers are undefined"
