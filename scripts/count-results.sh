#!/bin/sh
# count-results.sh DIR... — sum automake test results (.trs files) under the
# given build directories and print "N passed, N failed, N skipped".
# A build directory that has no results at all counts as one failure.
passed=0; failed=0; skipped=0
for d in "$@"; do
    n=$(find "$d" -name '*.trs' 2>/dev/null | wc -l)
    if [ "$n" -eq 0 ]; then failed=$((failed + 1)); continue; fi
    for r in $(find "$d" -name '*.trs' -exec sed -n 's/^:test-result: //p' {} +); do
        case "$r" in
            PASS|XFAIL) passed=$((passed + 1)) ;;
            SKIP) skipped=$((skipped + 1)) ;;
            *) failed=$((failed + 1)) ;;
        esac
    done
done
echo "$passed passed, $failed failed, $skipped skipped"
