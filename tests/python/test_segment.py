# tests/python/test_segment.py: segment() against `arges segment --json --seg`, its options (the
# C++ fields' names, the tool's flags made of them) and methods, and the segmentation scores
# against `arges seg-eval`.
import numpy as np
import pytest

import arges


def tool_segmentation(tool, mesh, tmp_path, *options):
    seg = tmp_path / "tool.seg"
    out = tool("segment", mesh, "--json", "--seg", seg, *options)
    return out, arges.read_seg(seg)


def same_parts(python, tool_json):
    assert len(python.parts) == len(tool_json["parts"])
    for p, t in zip(python.parts, tool_json["parts"]):
        assert p.label == t["label"] and p.kind == t["kind"] and p.face_count == t["faces"]
        assert p.area_fraction == pytest.approx(t["area_fraction"], rel=1e-5)
        if p.kind == "protrusion":
            assert p.representative == t["representative"] and p.source == t["source"]


@pytest.mark.parametrize("name", ["c2_1.off", "c3_2.off", "c5_3.off"])
def test_segment_equals_the_tool(tool, creatures, tmp_path, name):
    V, F, _ = arges.read_mesh(creatures / name)
    s = arges.segment(V, F)
    out, labels = tool_segmentation(tool, creatures / name, tmp_path)
    assert s.labels.dtype == np.int32 and s.labels.shape == (len(F),)
    assert np.array_equal(s.labels, labels)
    same_parts(s, out)
    assert s.part_count == len(out["parts"]) and s.protrusion_count == s.part_count - 1
    assert len(s.salient) == out["salient_points"] and s.groups == out["groups"]
    assert set(s.timings_ms) == set(out["timings_ms"]) - {"read"}


@pytest.mark.parametrize("method, options, flags", [
    ("paper", {"group_factor": 0.4, "keep_without_jump": True},
     ["--group-factor", "0.4", "--keep-without-jump"]),
    ("merge_tree", {"persistence": 0.2, "refine": False, "cut": "saddle"},
     ["--persistence", "0.2", "--no-refine", "--cut", "saddle"]),
    ("merge_tree", {"wall": 0.1, "wall_share": 0.5, "wall_min_area": 0.01},
     ["--wall", "0.1", "--wall-share", "0.5", "--wall-min-area", "0.01"]),
    ("merge_tree", {"smoothing": 0, "handles": 0},
     ["--smoothing", "0", "--handles", "0"]),
    ("merge_tree", {"blade": 1.2, "blade_aspect": 0.6, "blade_reach": 0.8},
     ["--blade", "1.2", "--blade-aspect", "0.6", "--blade-reach", "0.8"]),
    ("merge_tree", {"crease": 2.0, "crease_length": 0.2, "crease_band": 0.05,
                    "crease_smoothing": 10, "crease_reach": 0.3, "crease_levels": 1},
     ["--crease", "2", "--crease-length", "0.2", "--crease-band", "0.05",
      "--crease-smoothing", "10", "--crease-reach", "0.3", "--crease-levels", "1"]),
    ("whole", {}, []),
])
def test_methods_and_options_are_the_tools(tool, creatures, tmp_path, method, options, flags):
    V, F, _ = arges.read_mesh(creatures / "c5_1.off")
    s = arges.segment(V, F, method=method, **options)
    out, labels = tool_segmentation(tool, creatures / "c5_1.off", tmp_path, "--method", method,
                                    *flags)
    assert np.array_equal(s.labels, labels)
    same_parts(s, out)


def test_segmentation_options_are_checked(creatures):
    V, F, _ = arges.read_mesh(creatures / "c2_2.off")
    with pytest.raises(ValueError, match="paper, merge_tree, sdf or whole"):
        arges.segment(V, F, method="nope")
    with pytest.raises(ValueError, match="no option group_factor.*method paper"):
        arges.segment(V, F, group_factor=0.3)  # the default method is merge_tree
    with pytest.raises(ValueError, match="unknown option colour"):
        arges.segment(V, F, colour=3)
    # Values of the field's type: an integer is an int, a number an int or a float, a bool a
    # bool, an enum a str naming one of its values; out of the declared range a ValueError.
    with pytest.raises(TypeError, match="steps wants an integer, not float 2.5"):
        arges.segment(V, F, method="paper", steps=2.5)
    with pytest.raises(TypeError, match="base_vertices wants an integer, not str '64'"):
        arges.segment(V, F, method="paper", base_vertices="64")
    with pytest.raises(TypeError, match="base_vertices wants an integer, not float 64.5"):
        arges.segment(V, F, method="paper", base_vertices=64.5)
    with pytest.raises(TypeError, match="keep_without_jump wants a bool, not int 1"):
        arges.segment(V, F, method="paper", keep_without_jump=1)
    with pytest.raises(TypeError, match="delta wants a number, not bool True"):
        arges.segment(V, F, method="paper", delta=True)
    with pytest.raises(ValueError, match=r"base_vertices=0 is out of range \[1, 1024\]"):
        arges.segment(V, F, method="paper", base_vertices=0)
    with pytest.raises(ValueError, match="cut is saddle, jump or paper, not middle"):
        arges.segment(V, F, cut="middle")
    with pytest.raises(TypeError, match="linkage wants a str"):
        arges.segment(V, F, method="paper", linkage=1)


def test_scores_of_a_segmentation(creatures):
    V, F, _ = arges.read_mesh(creatures / "c3_1.off")
    truth = arges.read_seg(creatures / "c3_1.seg")
    same = arges.score_segmentation(V, F, truth, truth)
    assert same["rand_index"] == 0 and same["gce"] == 0 and same["cut_discrepancy"] == 0
    s = arges.segment(V, F).labels
    one = arges.score_segmentation(V, F, s, truth)
    assert 0 < one["rand_index"] < 0.1  # the creature's limbs are found
    assert one["hamming"] == pytest.approx((one["hamming_rm"] + one["hamming_rf"]) / 2)
    # Against a list of references: their mean.
    whole = np.zeros_like(truth)
    two = arges.score_segmentation(V, F, s, [truth, whole])
    other = arges.score_segmentation(V, F, s, whole)
    assert two["rand_index"] == pytest.approx((one["rand_index"] + other["rand_index"]) / 2)
    assert other["cut_discrepancy"] is None  # the whole object has no cut
    assert two["cut_discrepancy"] == pytest.approx(one["cut_discrepancy"])
    with pytest.raises(ValueError, match="no reference"):
        arges.score_segmentation(V, F, s, [])


def test_scores_equal_seg_eval_on_the_psb(tool, psb, tmp_path):
    """A PSB mesh segmented here and scored against its humans, against `arges seg-eval
    --labels` on the same labels."""
    mesh = "1"
    V, F, _ = arges.read_mesh(psb / "off" / f"{mesh}.off")
    s = arges.segment(V, F)
    humans = [arges.read_seg(p) for p in sorted((psb / "seg" / mesh).glob("*.seg"))]
    scores = arges.score_segmentation(V, F, s.labels, humans)
    mini = tmp_path / "psb"
    (mini / "off").mkdir(parents=True)
    (mini / "seg").mkdir()
    (mini / "off" / f"{mesh}.off").symlink_to(psb / "off" / f"{mesh}.off")
    (mini / "seg" / mesh).symlink_to(psb / "seg" / mesh)
    (mini / "labels.tsv").write_text(f"path\tclass\noff/{mesh}.off\tHuman\n")
    (tmp_path / "labels").mkdir()
    (tmp_path / "labels" / f"{mesh}.seg").write_text("".join(f"{x}\n" for x in s.labels))
    out = tool("seg-eval", mini, "--labels", tmp_path / "labels", "--json")
    row = out["all"]
    for ours, theirs in [("rand_index", "RI"), ("hamming", "HD"), ("gce", "GCE"),
                         ("lce", "LCE"), ("cut_discrepancy", "CD")]:
        assert scores[ours] == pytest.approx(row[theirs], rel=1e-5, abs=1e-9), ours
