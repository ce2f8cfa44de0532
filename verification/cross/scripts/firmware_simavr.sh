#!/usr/bin/env bash
# firmware_simavr.sh SOURCE_ROOT WORK
# The firmware's NMEA parser and telemetry encoder (target/gps/, target/telemetry/) run
# over a receiver capture (data/gps35_capture.nmea: the published example sentences, the
# malformed cases, noise) by driver/firmware_core.hpp twice: built for the host with g++,
# and for the ATmega2560 (16-bit int, like the C28x) run under simavr. The two record
# streams (every fix, rejection with its reason, telemetry frame as hex, the counters)
# must be equal byte for byte (issue 5).
set -euo pipefail
SOURCE_ROOT="$1"; work="$2"
source "$SOURCE_ROOT/verification/cross/scripts/cross_common.sh"
require_tool g++ avr-g++ avr-size simavr timeout od
rm -rf "$work" && mkdir -p "$work"
capture="$CROSS_DIR/data/gps35_capture.nmea"
sources=("$SOURCE_ROOT"/target/gps/*.cpp "$SOURCE_ROOT"/target/telemetry/*.cpp)
g++ "${CXX03_FLAGS[@]}" -I"$SOURCE_ROOT" "$CROSS_DIR/driver/firmware_host_driver.cpp" "${sources[@]}" -o "$work/host_driver"
"$work/host_driver" "$capture" > "$work/host.out"
{
  echo "#include <avr/pgmspace.h>"
  echo "static const uint8_t mpo_capture[] PROGMEM = {"
  od -An -v -tu1 "$capture" | tr -s ' ' | sed 's/^ //; s/ $//; s/ /, /g; s/$/,/'
  echo "};"
  echo "static const uint32_t mpo_capture_octets = sizeof(mpo_capture);"
} > "$work/capture.h"
avr-g++ -mmcu=atmega2560 -Os "${CXX03_FLAGS[@]}" -I"$SOURCE_ROOT" "-DMPO_CAPTURE_HEADER=\"$work/capture.h\"" \
  "$CROSS_DIR/driver/firmware_avr_driver.cpp" "${sources[@]}" -o "$work/firmware.elf"
run_simavr "$work/firmware.elf" "$work/avr"
avr-size "$work/firmware.elf" | tail -n 1
if ! cmp -s "$work/host.out" "$work/avr.out"; then
  echo "FAIL: the ATmega2560 run differs from the host's:" >&2
  diff "$work/host.out" "$work/avr.out" | head -n 20 >&2
  exit 1
fi
echo "OK: $(wc -l < "$work/host.out") records ($(grep -c '^F' "$work/host.out") fixes, $(grep -c '^R' "$work/host.out") rejections, $(grep -c '^T' "$work/host.out") telemetry frames) equal byte for byte on the host and under simavr"
