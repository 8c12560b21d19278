#!/usr/bin/env bash
# `pip install .` and `pip wheel .` as a user runs them (pyproject.toml,
# python/packaging/arges_build.py), in a fresh virtual environment:
#   pip_install_test.sh SOURCE BUILD_DIR WORK PYTHON
# BUILD_DIR is the build the backend reuses (built already, so nothing is compiled again);
# numpy comes from the system (--system-site-packages), nothing from the network (--no-index).
set -euo pipefail
source="$1" build="$2" work="$3" python="$4"
rm -rf "$work"
"$python" -m venv --system-site-packages "$work/venv"
pip=("$work/venv/bin/python" -m pip --disable-pip-version-check -q)
"${pip[@]}" install --no-build-isolation --no-index --config-settings "build-dir=$build" "$source"
"${pip[@]}" wheel --no-build-isolation --no-index --no-deps --config-settings "build-dir=$build" \
  -w "$work/dist" "$source"
ls "$work"/dist/arges-*-cp*.whl >/dev/null
cd "$work"  # not the source or build folder, whose module would shadow the installed one
"$work/venv/bin/python" - "$work/venv" <<'PY'
import pathlib, sys
import arges
p = pathlib.Path(arges.__file__)
assert p.is_relative_to(sys.argv[1]), f"arges imported from {p}, not the virtual environment"
assert p.with_name("arges.pyi").is_file(), "no stubs beside the installed module"
V, F, labels = arges.creature(limbs=2, vertices=500)
assert arges.segment(V, F).protrusion_count == 2
print(f"pip installed: {p}")
PY
"${pip[@]}" uninstall -y arges
