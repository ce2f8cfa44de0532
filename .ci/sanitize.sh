#!/usr/bin/env bash
# The sanitizer build of issue 4: `mpo` (the reference, the bit-true model and every
# generated configuration) built with -fsanitize=undefined,address in build-sanitize/,
# then the whole back-to-back suite on shortened logs (the first 20 s of each default log).
# Any sanitizer report aborts the run (-fno-sanitize-recover=all, halt_on_error), so a
# zero exit means no undefined behaviour and no memory error was seen. Warnings are not
# errors here (GCC's flow analysis under -fsanitize reports false maybe-uninitialized in
# libstdc++); the regular build keeps -Werror.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build="${1:-build-sanitize}"
mkdir -p "$build"
cmake -S . -B "$build" -DMPO_SANITIZE=ON -DMPO_WERROR=OFF -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j2 --target mpo
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=0:detect_leaks=1
export LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
"$build/verification/mpo" verify --short --short-seconds 20
