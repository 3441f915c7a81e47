#!/bin/sh
# Breach: run a Python-backed ctest (tests/CMakeLists.txt).
#   sh tests/with_python.sh PYTHON IMPORTS DIR CMD [ARG...]
# Runs CMD in DIR with PYTHON set to the first of PYTHON, /usr/bin/python3 and python3 that can
# `import IMPORTS`; exits 77 (ctest: skipped) when none can.
first=$1 imports=$2 dir=$3
shift 3
py=
for c in "$first" /usr/bin/python3 python3; do
  "$c" -c "import $imports" 2> /dev/null && { py=$c; break; }
done
[ -n "$py" ] || exit 77
cd "$dir" || exit 2
PYTHON=$py exec "$@"
