#!/bin/sh
# refs-current-2.sh — share 2 of 3 of refs-current.sh (see there).
exec sh "$(dirname "$0")/refs-current.sh" 2 3
