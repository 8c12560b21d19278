# tests/python/test_psb_perturbed.py: examples/python/psb_perturbed.py, a benchmark's copy made
# denser and noisier: the subdivision keeps the surface and carries the labels over, the noise
# moves vertices along their normals by the share asked, and the copy is laid out as the input.
import importlib.util
import pathlib
import subprocess
import sys

import numpy as np
import pytest

SCRIPT = pathlib.Path(__file__).parents[2] / "examples" / "python" / "psb_perturbed.py"
_spec = importlib.util.spec_from_file_location("psb_perturbed", SCRIPT)
perturbed = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(perturbed)

# A tetrahedron, counter-clockwise seen from outside.
V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def area(V, F):
    return np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1) / 2


def test_subdivision_keeps_the_surface_and_each_faces_children_in_place():
    V4, F4 = perturbed.subdivide(V, F)
    assert len(V4) == 4 + 6 and len(F4) == 16  # a vertex per edge, four faces per face
    # Face f's children are 4f .. 4f + 3 and cover it: a quarter of its area each, normals alike.
    a, a4 = area(V, F), area(V4, F4)
    assert np.allclose(a4.reshape(4, 4), a[:, None] / 4)
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    n4 = np.cross(V4[F4[:, 1]] - V4[F4[:, 0]], V4[F4[:, 2]] - V4[F4[:, 0]])
    assert (np.einsum("ij,ij->i", np.repeat(n, 4, axis=0), n4) > 0).all()
    # Closed: every edge in two faces.
    edges = np.sort(np.concatenate([F4[:, [0, 1]], F4[:, [1, 2]], F4[:, [2, 0]]]), axis=1)
    assert (np.unique(edges, axis=0, return_counts=True)[1] == 2).all()


def test_noise_moves_vertices_along_their_normals_by_the_share_asked():
    V4, F4 = perturbed.subdivide(*perturbed.subdivide(V, F))
    moved = perturbed.add_noise(V4, F4, 0.3, np.random.default_rng(1))
    shift = moved - V4
    length = np.linalg.norm(V4[F4[:, [1, 2, 0]]] - V4[F4], axis=2).mean()
    assert 0.15 * length < np.linalg.norm(shift, axis=1).std() < 0.45 * length
    # Along the normal: a vertex inside a face of the tetrahedron moves perpendicular to it.
    inside = np.where((V4 > 1e-9).all(axis=1) & (np.abs(V4.sum(axis=1) - 1) < 1e-9))[0]
    assert len(inside) > 0
    side = np.cross(shift[inside], np.ones(3) / np.sqrt(3))
    assert np.allclose(side, 0, atol=1e-12)


def test_the_copy_is_laid_out_as_the_benchmark(tmp_path):
    psb = tmp_path / "psb"
    (psb / "off").mkdir(parents=True)
    (psb / "seg" / "1").mkdir(parents=True)
    perturbed.write_off(psb / "off" / "1.off", V, F)
    (psb / "off" / "2.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n")
    (psb / "labels.tsv").write_text("path\tclass\noff/1.off\tA\noff/2.off\tB\n")
    (psb / "seg" / "1" / "1_0.seg").write_text("0\n0\n1\n1\n")
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, SCRIPT, psb, out, "--classes", "A", "--subdivide",
                        "--noise", "0.1"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (out / "labels.tsv").read_text() == "path\tclass\noff/1.off\tA\n"
    V4, F4 = perturbed.read_off(out / "off" / "1.off")
    assert len(F4) == 16
    assert np.loadtxt(out / "seg" / "1" / "1_0.seg", dtype=int).tolist() == [0] * 8 + [1] * 8
    # A broken mesh is named.
    r = subprocess.run([sys.executable, SCRIPT, psb, out, "--classes", "B"],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "2.off: face 0 is not a triangle" in r.stderr
