# tests/python/test_meshes.py: reading, repairing, the checks of numpy arrays, and the errors.
import numpy as np
import pytest

import arges
from conftest import write_off


def test_read_mesh_gives_float64_vertices_and_int32_faces(creatures):
    V, F, report = arges.read_mesh(creatures / "c3_1.off")
    assert V.dtype == np.float64 and V.shape[1] == 3 and V.flags.c_contiguous
    assert F.dtype == np.int32 and F.shape[1] == 3
    assert F.min() == 0 and F.max() == len(V) - 1
    assert report["changed"] is False


def test_read_mesh_repairs_and_reports(creatures, tmp_path):
    V, F, _ = arges.read_mesh(creatures / "c2_1.off")
    broken = F.copy()
    broken[7] = broken[7][::-1]  # one face flipped
    write_off(tmp_path / "flipped.off", V, broken)
    V2, F2, report = arges.read_mesh(tmp_path / "flipped.off")
    assert report["changed"] is True
    assert report["input_defect"] == "inconsistent_orientation"
    assert report["faces_flipped"] == 1
    assert np.array_equal(F2, F)
    # Validated only: the defect is an arges.MeshError naming the file.
    with pytest.raises(arges.MeshError, match="flipped.off") as e:
        arges.read_mesh(tmp_path / "flipped.off", repair=False)
    assert e.value.defect == "inconsistent_orientation"
    assert isinstance(e.value, ValueError)


def test_read_mesh_errors(creatures, tmp_path):
    with pytest.raises(FileNotFoundError, match="missing.off"):
        arges.read_mesh(tmp_path / "missing.off")
    (tmp_path / "junk.off").write_text("OFF\n3 1 0\n0 0 0\n")
    with pytest.raises(arges.MeshError, match="junk.off") as e:
        arges.read_mesh(tmp_path / "junk.off")
    assert e.value.defect == "unreadable"
    with pytest.raises(ValueError, match="unknown option max_holes"):
        arges.read_mesh(creatures / "c2_1.off", max_holes=3)
    with pytest.raises(ValueError, match="no repair option"):
        arges.read_mesh(creatures / "c2_1.off", repair=False, max_patch_area=0.2)


def test_a_hole_is_filled_within_the_repair_options(creatures, tmp_path):
    V, F, _ = arges.read_mesh(creatures / "c5_1.off")
    write_off(tmp_path / "hole.off", V, F[1:])  # one face missing: a hole of 3 edges
    _, F2, report = arges.read_mesh(tmp_path / "hole.off")
    assert report["holes_filled"] == 1 and len(F2) == len(F)
    with pytest.raises(arges.MeshError, match="hole"):
        arges.read_mesh(tmp_path / "hole.off", max_hole_perimeter=1e-9)


@pytest.fixture(scope="module")
def mesh(creatures):
    V, F, _ = arges.read_mesh(creatures / "c3_2.off")
    return V, F


def test_vertices_of_any_real_dtype_or_layout_are_converted(mesh):
    """V as numpy users hold it: another float dtype, a list, a Fortran-ordered or strided view,
    integers; each segments as the float64 array does (float32 widened exactly: the float32
    mesh's own result)."""
    V, F = mesh
    want = arges.segment(V, F).labels
    W = np.zeros((len(V), 4))
    W[:, :3] = V
    for given in (V.tolist(), np.asfortranarray(V), W[:, :3]):
        assert np.array_equal(arges.segment(given, F).labels, want)
    V32 = V.astype(np.float32)
    assert np.array_equal(arges.segment(V32, F).labels, arges.segment(V32.astype(np.float64), F).labels)
    assert arges.segment(np.round(V * 1000).astype(np.int64), F).labels.shape == want.shape


def test_what_cannot_stand_for_vertices_is_refused(mesh):
    V, F = mesh
    with pytest.raises(ValueError, match=r"V must be an array of shape \(n, 3\) of real numbers, not a complex128"):
        arges.segment(V.astype(np.complex128), F)
    with pytest.raises(ValueError, match="not a bool"):
        arges.segment(V > 0, F)
    with pytest.raises(ValueError, match=r"V must be .*shape \(n, 3\).*shape \(\d+, 2\)"):
        arges.segment(np.ascontiguousarray(V[:, :2]), F)
    with pytest.raises(ValueError, match="V must be .* not a list numpy cannot read"):
        arges.segment([[0, 0, 0], [1, 2]], F)
    with pytest.raises(ValueError, match="F is missing"):
        arges.segment(V)


def test_faces_of_any_integer_dtype_or_layout_are_converted(mesh):
    V, F = mesh
    want = arges.segment(V, F).labels
    G = np.zeros((len(F), 6), np.int64)
    G[:, ::2] = F
    for given in (F.astype(np.int64), F.astype(np.uint32), F.astype(np.uint16), F.tolist(),
                  np.asfortranarray(F), G[:, ::2]):
        assert np.array_equal(arges.segment(V, given).labels, want)
    with pytest.raises(ValueError, match=r"F must be an array of shape \(m, 3\) of integers.*float64.*astype\(numpy.int64\)"):
        arges.segment(V, F.astype(np.float64))
    with pytest.raises(ValueError, match=r"F must be .*\(m, 3\)"):
        arges.segment(V, F.reshape(-1))
    huge = F.astype(np.uint64)
    huge[0, 0] = 2**63
    with pytest.raises(ValueError, match="2\\^63 or more"):
        arges.segment(V, huge)


def test_a_mesh_object_stands_for_v_and_f(mesh):
    """Any object with `vertices` and `faces` (trimesh.Trimesh, Open3D's arrays) is V and F."""
    V, F = mesh

    class Mesh:
        vertices = V.astype(np.float32).astype(np.float64)
        faces = F.astype(np.int64)

    assert np.array_equal(arges.segment(Mesh()).labels, arges.segment(V, F).labels)
    with pytest.raises(ValueError, match="F must be omitted"):
        arges.segment(Mesh(), F)


def test_face_indices_must_be_in_range(mesh):
    V, F = mesh
    out = F.copy()
    out[5, 2] = len(V)
    with pytest.raises(arges.MeshError, match=r"F\[5, 2\] = \d+ is out of range") as e:
        arges.segment(V, out)
    assert e.value.defect == "index_out_of_range"
    out[5, 2] = -1
    with pytest.raises(arges.MeshError, match="out of range"):
        arges.segment(V, out)


def test_invalid_meshes_raise_mesh_error(mesh):
    V, F = mesh
    with pytest.raises(arges.MeshError) as e:
        arges.segment(V, F[1:])
    assert e.value.defect == "open_boundary"
    with pytest.raises(arges.MeshError) as e:
        arges.segment(V, np.zeros((0, 3), np.int32))
    assert e.value.defect == "empty"


def test_labels_must_be_one_int_per_face(mesh):
    V, F = mesh
    labels = arges.segment(V, F).labels
    with pytest.raises(ValueError, match=r"labels has \d+ labels for \d+ faces"):
        arges.arg(V, F, labels[1:])
    with pytest.raises(ValueError, match="labels must be a 1-D array of integers"):
        arges.arg(V, F, labels.astype(np.float64))
    arges.arg(V, F, labels.astype(np.int64))
    arges.arg(V, F, labels.astype(np.uint8).tolist())
