# tests/python/test_dask.py: examples/python/index_with_dask.py on a local cluster of 2 workers,
# one of them killed while indexing its shard: the merged database holds the objects, classes and
# ARGs of a single `arges index` run.
import os
import pathlib
import subprocess
import sys

import pytest

import arges

pytest.importorskip("distributed")

SCRIPT = pathlib.Path(__file__).parents[2] / "examples" / "python" / "index_with_dask.py"


def test_dask_shards_merged_equal_one_index_run(tool, creatures, tmp_path):
    single = tmp_path / "single.arges"
    tool("index", creatures / "labels.tsv", "-o", single, "--attributes", "mpeg7")
    # A tool that kills its worker process the first time it is asked for shard 1: the lost
    # worker's shard must be computed again.
    marker = tmp_path / "killed"
    wrapper = tmp_path / "arges"
    wrapper.write_text(
        "#!/bin/bash\n"
        f'if [[ " $* " == *" --shard 1/2 "* && ! -e {marker} ]]; then\n'
        f"  touch {marker}; kill -9 $PPID; exit 1\n"
        "fi\n"
        'exec "$ARGES_REAL_TOOL" "$@"\n')
    wrapper.chmod(0o755)
    merged = tmp_path / "merged.arges"
    env = dict(os.environ, ARGES_REAL_TOOL=os.environ["ARGES_TOOL"])
    r = subprocess.run([sys.executable, SCRIPT, creatures / "labels.tsv", "-o", merged,
                        "--workers", "2", "--tool", wrapper, "--", "--attributes", "mpeg7"],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    assert marker.exists()  # a worker was lost, and its shard done again
    a, b = arges.Database.open(single), arges.Database.open(merged)
    assert a.names == b.names and a.classes == b.classes
    assert all(a.graph(i) == b.graph(i) for i in range(len(a)))
    assert a.skipped == b.skipped and a.method_parameters == b.method_parameters
    # Not byte for byte: `arges index --shard` records an object's ordinal within its shard,
    # not within the labels file (its ordinals are not given to add_meshes).
