# tests/python/test_psb_bounds.py: examples/python/psb_bounds.py, the bounds of a PSB class's
# Rand Index error: its error against hand-counted pairs, against `arges seg-eval --labels` on
# the benchmark, and its merges on a made-up benchmark folder.
import importlib.util
import pathlib
import subprocess
import sys

import numpy as np
import pytest

SCRIPT = pathlib.Path(__file__).parents[2] / "examples" / "python" / "psb_bounds.py"
_spec = importlib.util.spec_from_file_location("psb_bounds", SCRIPT)
bounds = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bounds)


def test_rand_index_error_counts_the_pairs_that_disagree():
    # [0 0 1 1] against [0 0 0 1]: of the 6 pairs, (0,2) and (1,2) are apart in one and
    # together in the other, (2,3) the reverse: 3 disagree.
    assert bounds.rand_index_error([0, 0, 1, 1], [0, 0, 0, 1]) == pytest.approx(0.5)
    assert bounds.rand_index_error([0, 0, 1, 1], [5, 5, 7, 7]) == 0  # names do not matter
    with pytest.raises(ValueError):
        bounds.rand_index_error([0, 1], [0, 1, 2])


def test_small_segments_merge_into_the_largest():
    labels = np.array([0] * 90 + [1] * 6 + [2] * 4)
    merged = bounds.merge_small(labels, 0.05)
    assert (merged[:96] == labels[:96]).all() and (merged[96:] == 0).all()
    assert (bounds.merge_small(labels, 0) == labels).all()


def test_the_oracle_merges_the_parts_the_humans_do_not_cut():
    human = np.array([0] * 6 + [1] * 4)
    labels = np.array([0] * 3 + [2] * 3 + [1] * 4)  # part 2 is a piece of the human's core
    base, best = bounds.oracle_merge(labels, [human])
    assert base > 0 and best == 0
    assert bounds.oracle_merge(human, [human]) == (0, 0)  # nothing to gain: nothing merged


def make_benchmark(folder):
    """Two meshes of class A, each with two human segmentations, and labels for both."""
    (folder / "seg").mkdir(parents=True)
    (folder / "labels.tsv").write_text("path\tclass\noff/1.off\tA\noff/2.off\tA\n")
    humans = {"1": ([0] * 8 + [1] * 2, [0] * 8 + [1] * 2),
              "2": ([0] * 4 + [1] * 6, [0] * 4 + [1] * 5 + [2])}
    for mesh, segs in humans.items():
        (folder / "seg" / mesh).mkdir()
        for k, s in enumerate(segs):
            (folder / "seg" / mesh / f"{mesh}_{k}.seg").write_text("\n".join(map(str, s)) + "\n")
    (folder / "mine").mkdir()
    for mesh in humans:
        (folder / "mine" / f"{mesh}.seg").write_text("0\n" * 10)
    return humans


def test_the_command_prints_both_bounds(tmp_path):
    humans = make_benchmark(tmp_path)
    r = subprocess.run([sys.executable, SCRIPT, tmp_path, "--classes", "A", "--below", "0,0.2",
                        "--labels", tmp_path / "mine"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    # Mesh 1's humans agree (0); mesh 2's differ in the last face, apart from the 5 faces of
    # its segment in one (5 pairs of 45 disagree). With segments under 0.2 merged, the second
    # human's lone face joins its largest segment, so it agrees with the first (0), while the
    # first, unchanged, still disagrees with the second as it is (5 / 45).
    floor, merged = (0 + 5 / 45) / 2, (0 + (0 + 5 / 45) / 2) / 2
    one = lambda s: bounds.rand_index_error([0] * 10, s)
    labels = np.mean([np.mean([one(s) for s in humans[m]]) for m in humans])
    assert f"humans against each other {floor:.3f}, {merged:.3f} (parts under 0.2 merged)" in r.stdout
    assert f"labels {labels:.3f}, best merge into the core {labels:.3f} (2 meshes)" in r.stdout


def test_a_broken_labels_file_is_named(tmp_path):
    make_benchmark(tmp_path)
    (tmp_path / "mine" / "2.seg").write_text("0\n1\n")  # 2 labels for 10 faces
    r = subprocess.run([sys.executable, SCRIPT, tmp_path, "--classes", "A",
                        "--labels", tmp_path / "mine"], capture_output=True, text=True)
    assert r.returncode == 0 and "2.seg: 2 labels for 10 faces, mesh skipped" in r.stderr
    assert "(1 meshes)" in r.stdout
    r = subprocess.run([sys.executable, SCRIPT, tmp_path / "absent", "--classes", "A"],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "labels.tsv: no such file" in r.stderr


def test_its_error_is_seg_evals(tool, psb, tmp_path):
    # The labels of `arges segment` for two fish, scored by the script and by seg-eval.
    for mesh in ("221", "222"):
        tool("segment", psb / "off" / f"{mesh}.off", "--seg", tmp_path / f"{mesh}.seg")
    scored = tool("seg-eval", psb, "--labels", tmp_path, "--classes", "Fish", "--limit", "2",
                  "--json")
    expected = np.mean([bounds.oracle_merge(bounds.read_seg(tmp_path / f"{m}.seg"),
                                            [bounds.read_seg(p) for p in
                                             sorted((psb / "seg" / m).glob("*.seg"))])[0]
                        for m in ("221", "222")])
    assert scored["classes"]["Fish"]["RI"] == pytest.approx(expected, abs=1e-5)
