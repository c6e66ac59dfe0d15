#!/bin/sh
# refs-current-3.sh — share 3 of 3 of refs-current.sh (see there).
exec sh "$(dirname "$0")/refs-current.sh" 3 3
