#!/usr/bin/env bash
# The installed module: install_test.sh CMAKE BUILD_DIR PREFIX PYTHON_DIR PYTHON. Installs the
# build into PREFIX and imports arges from PREFIX/PYTHON_DIR (ARGES_PYTHON_INSTALL_DIR), its
# stubs beside it.
set -euo pipefail
cmake="$1" build="$2" prefix="$3" dir="$4" python="$5"
rm -rf "$prefix"
"$cmake" --install "$build" --prefix "$prefix" >/dev/null
cd "$prefix"  # not the build folder, whose module the current directory would shadow it with
PYTHONPATH="$prefix/$dir" "$python" - "$prefix" <<'PY'
import pathlib, sys
import arges
p = pathlib.Path(arges.__file__)
assert p.is_relative_to(sys.argv[1]), f"arges imported from {p}, not the install"
assert p.with_name("arges.pyi").is_file(), "no stubs beside the installed module"
V, F, labels = arges.creature(limbs=2, vertices=500)
assert arges.segment(V, F).protrusion_count == 2
print(f"installed: {p}")
PY
