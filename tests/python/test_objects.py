# tests/python/test_objects.py: the module's objects behave like Python's: a Segmentation's
# parts as data (face indices, submeshes, the protrusion function, the salient vertices, its
# picture) and pickling; a Database filled from memory (add, add_many) equal to one indexed
# from files, used as a container (len, indexing by position and name, slices, iteration, in,
# del), queried by a path, and its distance of one pair equal to its matrix's entry to the bit.
import pickle

import numpy as np
import pytest

import arges
from conftest import KINDS, SEEDS


@pytest.fixture(scope="module")
def segmented(creatures):
    V, F, _ = arges.read_mesh(creatures / "c5_2.off")
    return V, F, arges.segment(V, F)


def test_parts_are_data(segmented):
    V, F, s = segmented
    assert [p.label for p in s.parts] == list(range(s.part_count))
    assert s.parts[0].kind == "core" and s.parts[0].representative is None
    covered = np.concatenate([p.face_indices for p in s.parts])
    assert np.array_equal(np.sort(covered), np.arange(len(F)))  # a partition of the faces
    for p in s.parts:
        assert np.array_equal(p.face_indices, np.flatnonzero(s.labels == p.label))
        assert p.face_count == len(p.face_indices)
    assert sum(p.area_fraction for p in s.parts) == pytest.approx(1.0)
    limb = s.parts[1]
    assert limb.kind == "protrusion" and limb.representative in s.representatives
    assert 0 <= limb.source < len(V)


def test_a_submesh_is_the_part_s_faces(segmented):
    V, F, s = segmented
    for p in s.parts:
        W, G, index = p.submesh(return_index=True)
        assert np.array_equal(index, np.unique(F[p.face_indices]))  # its vertices, in order
        assert np.array_equal(W, V[index]) and G.dtype == np.int32
        assert np.array_equal(index[G], F[p.face_indices])  # the same faces, renumbered
        W2, G2 = p.submesh()
        assert np.array_equal(W2, W) and np.array_equal(G2, G)


def test_the_protrusion_function_and_the_salient_vertices(segmented):
    V, F, s = segmented
    assert s.pf.shape == (len(V),) and s.pf.dtype == np.float64
    assert np.isfinite(s.pf).all() and s.pf.min() >= 0
    assert s.salient.dtype == np.int32 and len(s.salient) > 0
    assert set(s.representatives) <= set(s.salient)
    assert len(s.salient_groups) == len(s.salient) and s.groups == len(s.representatives)
    # Salient points are where pf is high: each above the median of pf.
    assert (s.pf[s.salient] > np.median(s.pf)).all()
    # Views of the segmentation's own data: read-only, and alive after it is gone.
    labels = s.labels
    with pytest.raises(ValueError, match="read-only"):
        labels[0] = 1
    t = arges.segment(V, F)
    kept = t.pf
    del t
    assert np.array_equal(kept, s.pf)
    assert np.array_equal(s.vertices, V) and np.array_equal(s.faces, F)


def test_the_picture_is_the_tool_s(tool, creatures, segmented, tmp_path):
    _, _, s = segmented
    svg = s.to_svg(title="c5_2.off")
    tool("segment", creatures / "c5_2.off", "--svg", tmp_path / "tool.svg")
    assert svg == (tmp_path / "tool.svg").read_text()
    assert svg.startswith("<svg") and svg.count("<circle") > 0
    assert s.to_svg(salient=False).count("<circle") == 0
    with pytest.raises(ValueError, match="view_size"):
        s.to_svg(view_size=10**6)


def test_segmentations_and_args_pickle(segmented):
    V, F, s = segmented
    t = pickle.loads(pickle.dumps(s))
    for name in ("labels", "pf", "salient", "salient_groups", "representatives", "arg_labels",
                 "vertices", "faces"):
        assert np.array_equal(getattr(t, name), getattr(s, name)), name
    assert [(p.label, p.kind, p.face_count, p.area_fraction, p.representative, p.source)
            for p in t.parts] == [(p.label, p.kind, p.face_count, p.area_fraction,
                                   p.representative, p.source) for p in s.parts]
    assert t.to_svg() == s.to_svg() and t.timings_ms == s.timings_ms
    g = arges.arg(V, F, s.labels)
    h = pickle.loads(pickle.dumps(g))
    assert h == g and arges.distance(h, g) == 0 and h.parameters == g.parameters
    # A damaged pickle is refused, not read.
    with pytest.raises((OSError, ValueError)):
        arges.ARG.__new__(arges.ARG).__setstate__((g.attributes, g.parameters, b"\x07\x00"))
    bad = list(s.__getstate__())
    bad[3] = np.full(len(F), 99)  # labels of parts that are not there
    with pytest.raises(ValueError):
        arges.Segmentation.__new__(arges.Segmentation).__setstate__(tuple(bad))


@pytest.fixture(scope="module")
def indexed(creatures):
    db = arges.Database()
    db.index(creatures / "labels.tsv", threads=2)
    return db


def test_a_database_filled_from_memory_equals_one_indexed(creatures, indexed):
    items = arges.read_labels(creatures / "labels.tsv")
    meshes = [arges.read_mesh(path)[:2] for _, path, _ in items]
    db = arges.Database()
    report = db.add_many([n for n, _, _ in items], meshes, [c for *_, c in items], threads=2)
    assert report == {"requested": len(items), "indexed": len(items), "skipped": []}
    assert db.names == indexed.names and db.classes == indexed.classes
    assert all(db[i].arg == indexed[i].arg for i in range(len(db)))
    assert np.array_equal(db.distance_matrix(), indexed.distance_matrix())  # fused, calibrated
    assert db.fusion == indexed.fusion
    # One at a time, by arrays, a mesh object and a path: the same objects.
    one = arges.Database()

    class Mesh:
        def __init__(self, V, F):
            self.vertices, self.faces = V, F

    for k, ((name, path, cls), (V, F)) in enumerate(zip(items, meshes)):
        if k % 3 == 0:
            one.add(name, V, F, cls)
        elif k % 3 == 1:
            one.add(name, Mesh(V, F), cls=cls)
        else:
            one.add(name, path, cls=cls)
    assert np.array_equal(one.distance_matrix(), indexed.distance_matrix())
    with pytest.raises(ValueError, match="in the database already"):
        one.add(items[0][0], *meshes[0], items[0][2])
    with pytest.raises(ValueError, match="class"):
        one.add("no class", *meshes[0])


def test_add_many_skips_what_it_cannot_segment(creatures):
    V, F, _ = arges.read_mesh(creatures / "c2_1.off")
    db = arges.Database(strict=True)
    open_mesh = (V, F[:-1])  # a face taken away: not closed, and strict does not repair
    report = db.add_many(["good", "open"], [(V, F), open_mesh], ["a", "b"])
    assert report["indexed"] == 1 and [n for n, *_ in report["skipped"]] == ["open"]
    assert "open" in report["skipped"][0][2] or "boundary" in report["skipped"][0][2]
    assert len(db) == 1 and [n for n, *_ in db.skipped] == ["open"]
    with pytest.raises(ValueError, match=r"meshes\[1\]"):
        db.add_many(["x", "y"], [(V, F), "not a mesh".encode()], ["a", "a"])
    with pytest.raises(ValueError, match="named twice"):
        db.add_many(["x", "x"], [(V, F), (V, F)], ["a", "a"])


def test_a_database_is_a_container(indexed):
    n = len(indexed)
    assert n == len(KINDS) * len(SEEDS)
    first = indexed[0]
    assert isinstance(first, arges.Object) and first == indexed[first.name]
    name, cls, g = first  # a named tuple
    assert (name, cls) == (indexed.names[0], indexed.classes[0]) and g == indexed.graph(0)
    assert indexed[-1] == indexed[n - 1]
    assert [o.name for o in indexed] == indexed.names
    assert [o.name for o in indexed[1:6:2]] == indexed.names[1:6:2]
    assert indexed.names[3] in indexed and "nothing" not in indexed and 3 not in indexed
    with pytest.raises(IndexError):
        indexed[n]
    with pytest.raises(KeyError):
        indexed["nothing"]
    with pytest.raises(TypeError):
        indexed[1.5]
    assert pickle.loads(pickle.dumps(first)) == first


def test_deleting_an_object_measures_the_fusion_again(creatures, indexed):
    db = arges.Database()
    db.index(creatures / "labels.tsv")
    gone = db.names[0]
    del db[gone]
    assert gone not in db and len(db) == len(indexed) - 1
    rest = arges.Database()
    items = arges.read_labels(creatures / "labels.tsv")[1:]
    rest.index([p for _, p, _ in items], [c for *_, c in items], names=[n for n, *_ in items])
    assert np.array_equal(db.distance_matrix(), rest.distance_matrix())
    with pytest.raises(KeyError):
        del db[gone]


def test_the_distance_of_a_pair_is_the_matrix_s(creatures, indexed):
    matrix = indexed.distance_matrix()
    n = len(indexed)
    for i in range(n):
        for j in range(n):
            assert indexed.distance(i, j) == matrix[i, j]  # to the bit, fused
    assert indexed.distance(indexed.names[2], indexed.names[5]) == matrix[2, 5]
    # Not the parts' EMD alone: the database fuses a global distance.
    assert indexed.fusion["weight"] > 0
    assert arges.distance(indexed[2].arg, indexed[5].arg) != matrix[2, 5]
    # ARGs of the database's own describing rank as its queries do.
    path = creatures / "c3_2.off"
    q = indexed.arg_of(path)
    answers = indexed.query(path, k=n)
    for name, _, d in answers:
        assert indexed.distance(q, name) == pytest.approx(d, rel=1e-12)
    assert answers == indexed.query(*arges.read_mesh(path)[:2], k=n)
    with pytest.raises(ValueError, match="whole attributes"):
        V, F, _ = arges.read_mesh(path)
        indexed.distance(arges.arg(V, F, arges.segment(V, F).labels), 0)
    with pytest.raises(IndexError):
        indexed.distance(0, n)


def test_args_cross_processes_and_fill_a_database(creatures, indexed):
    from concurrent.futures import ProcessPoolExecutor
    import multiprocessing

    # ARGs made in worker processes (as on Dask workers), pickled back and added.
    paths = [str(p) for _, p, _ in arges.read_labels(creatures / "labels.tsv")]
    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        graphs = list(pool.map(describe_with_defaults, paths))
    db = arges.Database()
    for (name, _, cls), g in zip(arges.read_labels(creatures / "labels.tsv"), graphs):
        db.add(name, g, cls=cls)
    assert np.array_equal(db.distance_matrix(), indexed.distance_matrix())
    with pytest.raises(ValueError, match="attributes"):
        db.add("mpeg7", arges.Database(attributes="mpeg7").arg_of(paths[0]), cls="x")


def describe_with_defaults(path):
    return arges.Database().arg_of(path)
