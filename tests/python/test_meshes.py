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


def test_vertices_must_be_float64_c_contiguous_n_by_3(mesh):
    V, F = mesh
    with pytest.raises(ValueError, match="V must be a float64 array.*not a float32 array"):
        arges.segment(V.astype(np.float32), F)
    with pytest.raises(ValueError, match="V must be C-contiguous"):
        arges.segment(np.asfortranarray(V), F)
    with pytest.raises(ValueError, match=r"V must be .*shape \(n, 3\).*shape \(\d+, 2\)"):
        arges.segment(np.ascontiguousarray(V[:, :2]), F)
    with pytest.raises(ValueError, match="V must be a numpy array, not list"):
        arges.segment(V.tolist(), F)


def test_faces_must_be_int_c_contiguous_in_range(mesh):
    V, F = mesh
    arges.segment(V, F.astype(np.int64))  # int64 is taken as well
    with pytest.raises(ValueError, match="F must be an int32 or int64 array.*float64"):
        arges.segment(V, F.astype(np.float64))
    with pytest.raises(ValueError, match="F must be C-contiguous"):
        arges.segment(V, F[::2])
    with pytest.raises(ValueError, match=r"F must be .*\(m, 3\)"):
        arges.segment(V, F.reshape(-1))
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
    with pytest.raises(ValueError, match="labels must be a 1-D int32 or int64 array"):
        arges.arg(V, F, labels.astype(np.float64))
    arges.arg(V, F, labels.astype(np.int64))
