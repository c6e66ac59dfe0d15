#!/bin/sh
# Quick start, command 2: run the whole test suite.  Builds what is missing
# (installing packages first if needed), runs `make check` in build/, runs the
# error-message and unit tests again under AddressSanitizer in build-asan/,
# prints the conformance table, and ends with the line "N passed, N failed".
cd "$(dirname "$0")"
top=$(pwd)
sh scripts/deps.sh || { echo "test: could not install dependencies"; echo "0 passed, 1 failed"; exit 1; }
status=0
sh scripts/build.sh build || status=1
if [ $status -eq 0 ]; then
    make -s -C build -j"$(nproc)" check >build/check.out 2>&1 || status=1
    grep -E '^(PASS|FAIL|SKIP|XFAIL|XPASS|ERROR):' build/check.out || true
fi
# AddressSanitizer pass over the tests that exercise error paths.
asan_flags="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer"
if sh scripts/build.sh build-asan CFLAGS="$asan_flags" CXXFLAGS="$asan_flags" LDFLAGS="-fsanitize=address,undefined"; then
    asan_tests=$(make -s -C build-asan print-asan-tests 2>/dev/null)
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1 \
        make -s -C build-asan -j"$(nproc)" check TESTS="$asan_tests" >build-asan/check.out 2>&1 || status=1
    grep -E '^(PASS|FAIL|SKIP|XFAIL|XPASS|ERROR):' build-asan/check.out | sed 's/^/asan /' || true
else
    status=1
fi
[ -x tests/conformance/table.sh ] && sh tests/conformance/table.sh build 2>/dev/null
# The end of each failed test's log, so a failure seen only in CI can be read.
for d in build build-asan; do
    for trs in $(grep -l '^:test-result: \(FAIL\|ERROR\)' $(find "$d" -name '*.trs' 2>/dev/null) 2>/dev/null); do
        echo "---- $d: ${trs%.trs}.log (last 40 lines)"
        tail -n 40 "${trs%.trs}.log"
    done
done
# Count results from the automake .trs files of both builds.
sh scripts/count-results.sh build build-asan
[ $status -eq 0 ]
