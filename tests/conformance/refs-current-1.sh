#!/bin/sh
# refs-current-1.sh — share 1 of 3 of refs-current.sh (see there).
exec sh "$(dirname "$0")/refs-current.sh" 1 3
