# need.sh — sourced by the bench scripts and bench/local.mk (never run on
# its own): what a fresh clone's `make bench` needs from the system,
# installed on first use.
#
# bench_install PACKAGE: apt-get install PACKAGE as root, or through sudo
# without a password; when that fails (a fresh container has no package
# lists), apt-get update once and try again.  Says so on stderr.  The
# caller checks the result (a command on PATH, a header) itself.
bench_install() {
    echo "bench: installing $1" >&2
    if [ "$(id -u)" = 0 ]; then
        as=""
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
        as="sudo -n"
    else
        echo "bench: cannot install $1 (not root, no password-less sudo)" >&2
        return 1
    fi
    # shellcheck disable=SC2086
    DEBIAN_FRONTEND=noninteractive $as apt-get install -y "$1" >/dev/null 2>&1 ||
        { DEBIAN_FRONTEND=noninteractive $as apt-get update >/dev/null 2>&1 &&
          DEBIAN_FRONTEND=noninteractive $as apt-get install -y "$1" >/dev/null 2>&1; } ||
        { echo "bench: installing $1 failed" >&2; return 1; }
}

# bench_need CMD PACKAGE: 0 if CMD is on PATH, installing PACKAGE first
# if it is not; 1 if it is still missing (the caller decides whether that
# skips a part or ends the benchmark).
bench_need() {
    command -v "$1" >/dev/null 2>&1 && return 0
    bench_install "$2" || true
    command -v "$1" >/dev/null 2>&1
}
