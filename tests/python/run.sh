#!/bin/sh
# The Python package's tests, as ctest runs them:
#   run.sh PYTHON SOURCE_DIR WORK_DIR PFAM_REFERENCE PFAM_PANEL [TESTS]
# installs src/python into a venv in WORK_DIR as the README says
# (python3 -m venv --system-site-packages, pip install --no-build-isolation,
# offline) and runs the test_*.py of TESTS (default tests/python; the
# examples' are in tests/examples/python) from WORK_DIR, outside the
# repository.
# Exits 77 (ctest's skip) with a message when numpy, the Python headers,
# venv or setuptools are missing.
set -eu
py=$1 src=$2 work=$3
PFAM_REFERENCE=$4
PFAM_PANEL=$5
tests=${6:-$src/tests/python}
export PFAM_REFERENCE PFAM_PANEL

skip() {
  echo "SKIP: $*"
  exit 77
}
"$py" -c "import numpy" 2>/dev/null ||
  skip "$py has no numpy (Debian: apt-get install python3-numpy)"
"$py" -c "import os, sys, sysconfig
sys.exit(not os.path.exists(os.path.join(sysconfig.get_paths()['include'], 'Python.h')))" ||
  skip "$py has no headers, Python.h (Debian: apt-get install python3-dev)"
"$py" -c "import setuptools, wheel" 2>/dev/null ||
  skip "$py has no setuptools or wheel (Debian: apt-get install python3-setuptools python3-wheel)"
"$py" -c "import ensurepip" 2>/dev/null ||
  skip "$py cannot make a venv (Debian: apt-get install python3-venv)"

mkdir -p "$work"
venv="$work/venv"
if [ ! -x "$venv/bin/pip" ]; then
  rm -rf "$venv"
  "$py" -m venv --system-site-packages "$venv"
fi
# the extension rebuilt when a source or header changed (setup.py lists them)
"$venv/bin/pip" install --no-build-isolation --no-index --no-deps --force-reinstall \
  --disable-pip-version-check --root-user-action=ignore -q "$src/src/python"
cd "$work"
"$venv/bin/python" -c "import parafoil_am as p; print('parafoil_am', p.version(), 'from', p.__file__)"
exec "$venv/bin/python" -m unittest discover -v -s "$tests" -p "test_*.py"
