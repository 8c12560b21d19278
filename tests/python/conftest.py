# tests/python/conftest.py: what the tests of the Python module share: the arges tool (its
# results are the reference), a collection of generated creatures written by the tool, and the
# Princeton Segmentation Benchmark when present. ctest sets ARGES_TOOL, ARGES_PSB_DIR and
# ARGES_TEST_DIR (python/CMakeLists.txt).
import json
import os
import pathlib
import shutil
import subprocess

import pytest

import arges

# The collection: three kinds of creatures (2, 3 and 5 limbs), three each, small for speed.
KINDS = (2, 3, 5)
SEEDS = (1, 2, 3)


def tool_path():
    return os.environ.get("ARGES_TOOL", "")


@pytest.fixture(scope="session")
def tool():
    """Runs the arges tool: tool("segment", MESH, "--json") -> stdout; JSON when asked."""
    exe = tool_path()
    if not exe:
        pytest.skip("the arges tool is not built (ARGES_TOOL unset)")

    def run(*args, check=True):
        r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"arges {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}")
        if "--json" in args and r.returncode == 0:
            return json.loads(r.stdout)
        return r

    return run


@pytest.fixture(scope="session")
def workdir(tmp_path_factory):
    base = os.environ.get("ARGES_TEST_DIR")
    if not base:
        return tmp_path_factory.mktemp("arges")
    path = pathlib.Path(base)
    shutil.rmtree(path, ignore_errors=True)
    path.mkdir(parents=True)
    return path


@pytest.fixture(scope="session")
def creatures(tool, workdir):
    """The folder of the collection: c{K}_{S}.off (written by `arges creature`), their
    ground-truth .seg files and labels.tsv (class limbsK)."""
    folder = workdir / "creatures"
    folder.mkdir()
    lines = ["path\tclass"]
    for k in KINDS:
        for s in SEEDS:
            name = f"c{k}_{s}.off"
            tool("creature", folder / name, "--limbs", k, "--bend", f"0.{s}", "--jitter", "0.1",
                 "--seed", s, "--vertices", 1500, "--labels", folder / f"c{k}_{s}.seg")
            lines.append(f"{name}\tlimbs{k}")
    (folder / "labels.tsv").write_text("\n".join(lines) + "\n")
    return folder


@pytest.fixture(scope="session")
def psb():
    """The unpacked Princeton Segmentation Benchmark (its folder), or a skip."""
    path = os.environ.get("ARGES_PSB_DIR", "")
    if not path or not (pathlib.Path(path) / "off").is_dir() or not (pathlib.Path(path) / "seg").is_dir():
        pytest.skip("the Princeton Segmentation Benchmark is not unpacked (ARGES_PSB_DIR)")
    return pathlib.Path(path)


def write_off(path, V, F):
    """A mesh as an OFF file, for meshes the tests break on purpose."""
    with open(path, "w") as out:
        out.write(f"OFF\n{len(V)} {len(F)} 0\n")
        for v in V:
            out.write(f"{v[0]!r} {v[1]!r} {v[2]!r}\n")
        for f in F:
            out.write(f"3 {f[0]} {f[1]} {f[2]}\n")
