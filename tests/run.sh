#!/bin/sh
# tests/run.sh: build the project and run every test.
# Installs what is missing on Debian (cmake, make, a C compiler, libcmocka-dev)
# when run as root, or through sudo when that is available.
set -eu
cd "$(dirname "$0")/.."

missing=""
command -v cmake >/dev/null 2>&1 || missing="$missing cmake"
command -v make >/dev/null 2>&1 || missing="$missing make"
command -v cc >/dev/null 2>&1 || missing="$missing gcc"
[ -f /usr/include/cmocka.h ] || missing="$missing libcmocka-dev"
if [ -n "$missing" ]; then
  if [ "$(id -u)" = 0 ]; then sudo=""; else sudo="sudo"; fi
  echo "tests/run.sh: installing$missing"
  $sudo apt-get update
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends $missing
fi

build="${PFAM_BUILD_DIR:-build}"
cmake -S . -B "$build" -DPFAM_BUILD_TESTS=ON
cmake --build "$build" -j2
cd "$build"
ctest --output-on-failure --no-tests=error
