# tests/python/test_retrieval.py: ARGs, distances and their correspondence, and the database
# against `arges index`, `arges query --json` and `arges eval --json` on the same files.
import filecmp

import numpy as np
import pytest

import arges
from conftest import KINDS, SEEDS


@pytest.fixture(scope="module")
def two(creatures):
    meshes = [arges.read_mesh(creatures / n)[:2] for n in ("c3_1.off", "c5_2.off")]
    return [(V, F, arges.segment(V, F).labels) for V, F in meshes]


def test_arg_and_distance(two):
    (Va, Fa, la), (Vb, Fb, lb) = two
    g, h = arges.arg(Va, Fa, la), arges.arg(Vb, Fb, lb)
    assert g.attributes == "crsp+profile" and g.node_count == la.max() + 1
    assert g.protrusion_count == 3 and h.protrusion_count == 5
    assert all(u.dtype == np.float64 and u.size > 0 for u in g.unary)
    assert arges.distance(g, g) == 0
    d = arges.distance(g, h)
    assert d > 0 and d == pytest.approx(arges.distance(h, g))
    assert arges.distance(g, h, amplifier="coefficient") != d
    d2, c = arges.distance(g, h, correspondence=True)
    assert d2 == d and c["distance"] == d
    assert (c["matched"][0]["a"], c["matched"][0]["b"]) == (0, 0)  # the cores
    assert len(c["matched"]) == 4 and len(c["deleted"]) == 2  # 3 of 5 limbs matched
    assert all(p["a"] is None for p in c["deleted"])  # h's extra limbs
    shares = [p["share"] for p in c["matched"] + c["deleted"]]
    assert sum(shares) == pytest.approx(1)
    assert g == arges.arg(Va, Fa, la) and not g == h


def test_attribute_policies_and_options(two):
    (V, F, labels), _ = two
    m = arges.arg(V, F, labels, attributes="mpeg7")
    assert m.attributes == "mpeg7" and [len(u) for u in m.unary] == [4] * 4
    assert [len(b) for b in m.binary] == [3] * 4
    c = arges.arg(V, F, labels, attributes="crsp", spheres=8)
    assert "spheres=8" in c.parameters
    with pytest.raises(ValueError, match="different attributes"):
        arges.distance(m, c)
    with pytest.raises(ValueError, match="unknown attribute set"):
        arges.arg(V, F, labels, attributes="colour")
    with pytest.raises(ValueError, match="unknown option colour"):
        arges.arg(V, F, labels, attributes="crsp", colour=1)
    with pytest.raises(TypeError, match="spheres wants an integer, not str"):
        arges.arg(V, F, labels, attributes="crsp", spheres="8")
    with pytest.raises(ValueError, match="amplifier is coefficient or power"):
        arges.distance(m, m, amplifier="square")


@pytest.fixture(scope="module")
def tool_db(tool, creatures, tmp_path_factory):
    path = tmp_path_factory.mktemp("db") / "tool.arges"
    tool("index", creatures / "labels.tsv", "-o", path)
    return path


@pytest.fixture(scope="module")
def py_db(creatures, tmp_path_factory):
    db = arges.Database()
    report = db.index(creatures / "labels.tsv", threads=2)
    assert report["indexed"] == len(KINDS) * len(SEEDS) and not report["skipped"]
    path = tmp_path_factory.mktemp("db") / "python.arges"
    db.save(path)
    return db, path


def test_index_writes_the_tools_file(tool_db, py_db):
    db, path = py_db
    assert filecmp.cmp(tool_db, path, shallow=False)  # byte for byte
    loaded = arges.Database.open(tool_db)
    assert loaded.names == db.names and loaded.classes == db.classes
    assert all(loaded.graph(i) == db.graph(i) for i in range(len(db)))
    assert (loaded.attributes, loaded.method) == ("crsp+profile", "merge_tree")
    assert loaded.method_parameters == db.method_parameters
    assert loaded.repair_parameters == db.repair_parameters
    assert loaded.labels_file == db.labels_file and db.labels_file.endswith("labels.tsv")


def test_query_equals_the_tool(tool, creatures, py_db):
    db, path = py_db
    for name in ("c2_1.off", "c5_3.off"):
        V, F, _ = arges.read_mesh(creatures / name)
        ours = db.query(V, F, k=5)
        theirs = tool("query", path, creatures / name, "-k", 5, "--json")["results"]
        assert [(n, c) for n, c, _ in ours] == [(r["name"], r["class"]) for r in theirs]
        assert [d for *_, d in ours] == pytest.approx([r["distance"] for r in theirs], rel=1e-8)
        assert ours[0] == (name, f"limbs{name[1]}", 0.0)
        assert db.query_arg(db.arg_of(V, F), k=5) == ours


def test_evaluate_equals_the_tool(tool, py_db):
    db, path = py_db
    ours = db.evaluate()
    theirs = tool("eval", path, "--json")
    assert ours["method"] == theirs["method"] == "EMD-CRSP+PROFILE/MT+G"
    assert ours["queries"] == theirs["queries"] == 9
    for key in ("NN", "FT", "ST", "E", "DCG"):
        assert ours["all"][key] == pytest.approx(theirs["all"][key], abs=1e-4)
        for c in theirs["classes"]:
            assert ours["classes"][c][key] == pytest.approx(theirs["classes"][c][key], abs=1e-4)
    sub = db.evaluate(classes=["limbs2", "limbs5"])
    theirs = tool("eval", path, "--json", "--classes", "limbs2,limbs5")
    assert sub["queries"] == 6
    assert sub["all"]["FT"] == pytest.approx(theirs["all"]["FT"], abs=1e-4)
    with pytest.raises(ValueError, match="no object of the class"):
        db.evaluate(classes=["limbs7"])


def test_node_weights_equal_the_tool(tool, creatures, py_db, two):
    db, path = py_db
    ours = db.evaluate(node_weights="area")
    theirs = tool("eval", path, "--json", "--node-weights", "area")
    assert ours["method"] == theirs["method"] == "EMD-CRSP+PROFILE/MT+G nw=area"
    for key in ("NN", "FT", "ST", "E", "DCG"):
        assert ours["all"][key] == pytest.approx(theirs["all"][key], abs=1e-4)
    V, F, _ = arges.read_mesh(creatures / "c5_3.off")
    mine = db.query(V, F, k=5, node_weights="sqrt_area")
    tools = tool("query", path, creatures / "c5_3.off", "-k", 5, "--json",
                 "--node-weights", "sqrt_area")
    assert [(n, c) for n, c, _ in mine] == [(r["name"], r["class"]) for r in tools["results"]]
    assert [d for *_, d in mine] == pytest.approx([r["distance"] for r in tools["results"]],
                                                 rel=1e-8)
    assert tools["matched"] == len(db)  # no sketch bounds under area weights: all matched
    assert not np.array_equal(db.distance_matrix(node_weights="area"), db.distance_matrix())
    (Va, Fa, la), (Vb, Fb, lb) = two
    g, h = arges.arg(Va, Fa, la), arges.arg(Vb, Fb, lb)
    assert arges.distance(g, h, node_weights="uniform") == arges.distance(g, h)
    assert arges.distance(g, h, node_weights="area") != arges.distance(g, h)
    with pytest.raises(ValueError, match="uniform, area, sqrt_area"):
        db.evaluate(node_weights="volume")
    with pytest.raises(ValueError, match="uniform node weights"):
        arges.distance(g, h, correspondence=True, node_weights="area")


def test_distance_matrix_and_evaluate_retrieval(py_db):
    db, _ = py_db
    d = db.distance_matrix()
    assert d.dtype == np.float64 and d.shape == (9, 9)
    assert np.array_equal(d, d.T) and not d.diagonal().any()
    assert np.array_equal(d, db.distance_matrix(threads=1))  # the same at any thread count
    # Fused by default: the parts' EMD in units of its mean, plus the global distance's share.
    f = db.fusion
    assert f["weight"] == 0.8 and f["part_scale"] > 0 and f["whole_scale"] > 0
    assert d[0, 1] > arges.distance(db.graph(0), db.graph(1)) / f["part_scale"]
    assert arges.evaluate_retrieval(d, db.classes)["all"] == db.evaluate()["all"]
    perfect = np.array([[0, 1, 5, 5], [1, 0, 5, 5], [5, 5, 0, 1], [5, 5, 1, 0]], np.float64)
    ev = arges.evaluate_retrieval(perfect, ["a", "a", "b", "b"])
    assert ev["all"]["NN"] == ev["all"]["FT"] == ev["all"]["DCG"] == 100
    assert set(ev["classes"]) == {"a", "b"} and ev["queries"] == 4
    with pytest.raises(ValueError, match="square array of real numbers"):
        arges.evaluate_retrieval(perfect[:3], ["a", "a", "b"])
    assert arges.evaluate_retrieval(perfect.astype(np.float32), ["a", "a", "b", "b"]) == ev
    assert arges.evaluate_retrieval(perfect.tolist(), ["a", "a", "b", "b"]) == ev


def test_fuse_distances():
    parts = np.array([[0, 1, 2], [1, 0, 3], [2, 3, 0]], np.float64)       # mean 2
    glob = np.array([[0, 40, 10], [40, 0, 10], [10, 10, 0]], np.float64)  # mean 20
    fused = arges.fuse_distances(parts, glob, 0.5)
    assert np.allclose(fused, parts / 2 + 0.5 * glob / 20)
    assert np.allclose(arges.fuse_distances(3 * parts, 0.1 * glob, 0.5), fused)
    assert np.allclose(arges.fuse_distances(parts, glob, 0), parts / 2)
    with pytest.raises(ValueError, match="weight"):
        arges.fuse_distances(parts, glob, -1)
    with pytest.raises(ValueError, match="square"):
        arges.fuse_distances(parts, np.ascontiguousarray(glob[:2, :2]), 1)


def test_options_and_policies_of_a_new_database(tool, creatures, tmp_path):
    """A database of other policies and options, built from a list of paths, equal to the
    tool's on the same labels file and options."""
    paths = [creatures / f"c{k}_1.off" for k in KINDS]
    db = arges.Database(attributes="mpeg7", method="paper", group_factor=0.4,
                        max_patch_area=0.2)
    db.index([str(p) for p in paths], [f"limbs{k}" for k in KINDS],
             names=[p.name for p in paths], threads=1)
    db.save(tmp_path / "py.arges")
    (tmp_path / "labels.tsv").write_text(
        "path\tclass\n" + "".join(f"{creatures}/{p.name}\tlimbs{k}\n" for p, k in zip(paths, KINDS)))
    tool("index", tmp_path / "labels.tsv", "-o", tmp_path / "tool.arges", "--attributes", "mpeg7",
         "--method", "paper", "--group-factor", "0.4", "--max-patch-area", "0.2")
    theirs = arges.Database.open(tmp_path / "tool.arges")
    assert theirs.attribute_parameters == db.attribute_parameters
    assert theirs.method_parameters == db.method_parameters
    assert theirs.repair_parameters == db.repair_parameters
    assert [theirs.graph(i) == db.graph(i) for i in range(3)] == [True] * 3
    assert np.array_equal(theirs.distance_matrix(), db.distance_matrix())
    # The paper's method fuses nothing unless told: the distance is the graphs' EMD.
    assert db.fusion == theirs.fusion == {"weight": 0, "part_scale": 1, "whole_scale": 1}
    assert db.distance_matrix()[0, 1] == arges.distance(db.graph(0), db.graph(1))
    assert arges.Database(method="paper", global_weight=0.3).fusion["weight"] == 0.3
    with pytest.raises(ValueError, match="not whole"):
        arges.Database(method="whole", global_weight=0.2)
    with pytest.raises(ValueError, match="no option group_factor"):
        arges.Database(group_factor=0.4)  # merge_tree's
    with pytest.raises(ValueError, match="unknown attribute set"):
        arges.Database(attributes="colour")
    with pytest.raises(ValueError, match="bands"):
        arges.Database(attributes="crsp", attribute_options={"bands": 4})
    assert "bands=4" in arges.Database(attributes="profile",
                                       attribute_options="bands=4").attribute_parameters


def test_skipped_meshes_merge_and_file_errors(creatures, tmp_path):
    (tmp_path / "broken.off").write_text("OFF\n3 1 0\n0 0 0\n")
    db = arges.Database(attributes="mpeg7")
    report = db.index([str(creatures / "c2_1.off"), str(tmp_path / "broken.off")], ["a", "b"],
                      names=["c2_1.off", "broken.off"])
    assert report["indexed"] == 1 and report["skipped"][0][:2] == ("broken.off", "b")
    assert "broken.off" in report["skipped"][0][2]
    assert db.skipped == report["skipped"] and len(db) == 1
    other = arges.Database(attributes="mpeg7")
    other.index([str(creatures / "c3_1.off")], ["c"], names=["c3_1.off"])
    merged = db.merge([other])
    assert merged.names == ["c2_1.off", "c3_1.off"] and len(merged.skipped) == 1
    with pytest.raises(ValueError, match="different policies"):
        db.merge([arges.Database()])
    with pytest.raises(FileNotFoundError):
        arges.Database.open(tmp_path / "none.arges")
    with pytest.raises(OSError, match="broken.off"):
        arges.Database.open(tmp_path / "broken.off")
    with pytest.raises(ValueError, match="2 paths, 1 classes"):
        db.index(["x", "y"], ["a"])


def test_a_changed_mesh_is_indexed_again(creatures, tmp_path):
    """A database records each mesh file's size and hash: another file under a name it holds,
    or another class, is computed again; saved and opened, it still knows them."""
    mesh = tmp_path / "a.off"
    mesh.write_bytes((creatures / "c2_1.off").read_bytes())
    db = arges.Database(attributes="mpeg7")
    db.index([str(mesh)], ["two"], names=["a.off"])
    db.save(tmp_path / "a.arges")
    mesh.write_bytes((creatures / "c5_1.off").read_bytes())
    again = arges.Database.open(tmp_path / "a.arges")
    report = again.index([str(mesh)], ["two"], names=["a.off"])
    assert report["indexed"] == 1 and report["already_present"] == 0
    assert report["changed"][0][:2] == ("a.off", "two")
    assert "its mesh file changed" in report["changed"][0][2]
    old = arges.Database.open(tmp_path / "a.arges")
    assert again.graph(0).node_count > old.graph(0).node_count  # five limbs, not two
    report = again.index([str(mesh)], ["five"], names=["a.off"])
    assert report["changed"] == [("a.off", "five", "its class changed (two, now five)")]
    assert again.index([str(mesh)], ["five"], names=["a.off"])["already_present"] == 1


def test_progress_threads_and_resume(creatures, py_db, tmp_path, monkeypatch):
    calls = []
    db = arges.Database()
    labels = creatures / "labels.tsv"
    monkeypatch.chdir(creatures)
    db.index("labels.tsv", threads=1, progress=lambda d, t: calls.append((d, t)),
             save_to=tmp_path / "p.arges")
    assert calls[-1] == (9, 9) and all(t == 9 for _, t in calls)
    assert db.labels_file == str(labels)  # absolute, as the tool records it
    assert [db.graph(i) == py_db[0].graph(i) for i in range(9)] == [True] * 9  # 1 or 2 threads
    again = arges.Database.open(tmp_path / "p.arges")
    assert again.index(labels)["already_present"] == 9

    def fail(done, total):
        raise RuntimeError("stop here")

    stopped = arges.Database()
    with pytest.raises(RuntimeError, match="stop here"):
        stopped.index(labels, threads=1, progress=fail, save_every=1)
    kept = len(stopped)
    assert kept < 9  # stopped early, what was kept is whole
    assert all(stopped.graph(i) == py_db[0].graph(i) for i in range(kept))
    assert stopped.index(labels)["indexed"] == 9 - kept
    assert stopped.names == py_db[0].names

    busy = arges.Database()
    with pytest.raises(ValueError, match="being filled"):  # from another thread, or progress
        busy.index(labels, progress=lambda d, t: len(busy))


def test_progress_bar_when_tqdm_is_installed(creatures, monkeypatch):
    """progress=None draws a tqdm bar (here a stand-in module recording what it is told) that
    reaches the total and is closed; False draws none; without tqdm, nothing either."""
    import sys
    import types

    bars = []

    class FakeTqdm:
        def __init__(self, total, unit, desc, disable):
            self.total, self.n, self.closed = total, 0, False
            bars.append(self)

        def update(self, k):
            self.n += k

        def close(self):
            self.closed = True

    labels = [str(p) for p in sorted(creatures.glob("*.off"))[:2]]
    monkeypatch.setitem(sys.modules, "tqdm", types.SimpleNamespace(tqdm=FakeTqdm))
    arges.Database().index(labels, ["a", "b"], threads=1)
    assert len(bars) == 1 and bars[0].n == bars[0].total == 2 and bars[0].closed
    arges.Database().index(labels, ["a", "b"], threads=1, progress=False)
    assert len(bars) == 1
    monkeypatch.setitem(sys.modules, "tqdm", None)  # import tqdm fails
    assert arges.Database().index(labels, ["a", "b"], threads=1)["indexed"] == 2
    with pytest.raises(ValueError, match="progress must be a callable"):
        arges.Database().index(labels, ["a", "b"], progress=3)
