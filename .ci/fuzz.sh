#!/usr/bin/env bash
# The NMEA parser's libFuzzer target (target/fuzz/nmea_fuzz.cpp, issue 5) for a bounded
# time: built with clang's -fsanitize=fuzzer,address,undefined, started from the committed
# corpus (target/fuzz/corpus/nmea, read only: new inputs go to a temporary folder). Any
# crash, hang (-timeout), sanitizer report or failed invariant exits non-zero and leaves the
# input that caused it in the work folder, whose path is printed.
# Usage: .ci/fuzz.sh [seconds] [work folder]   (default 60 s, build-fuzz)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source codegen/tests/runtime_cross/common.sh
require_tool clang++
seconds="${1:-60}"
work="${2:-build-fuzz}"
rm -rf "$work" && mkdir -p "$work/new"
clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -I. \
  target/fuzz/nmea_fuzz.cpp target/gps/nmea_parser.cpp target/gps/nmea_fields.cpp -o "$work/nmea_fuzz"
echo "fuzzing the NMEA parser for ${seconds} s (work folder $work)"
"$work/nmea_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/" "$work/new" target/fuzz/corpus/nmea 2>&1 | tail -n 25
