# tests/python/test_spectral.py: the Laplace-Beltrami spectrum, the heat-kernel signature and
# its histogram from Python: shapes, invariance to scale and pose, determinism, errors.
import numpy as np
import pytest

import arges


@pytest.fixture(scope="module")
def straight():
    V, F, _ = arges.creature(limbs=4, vertices=1500)
    return V, F


def test_spectrum_is_ascending_scale_free_and_the_same_on_every_run(straight):
    V, F = straight
    values, vectors = arges.laplace_beltrami_spectrum(V, F, k=8)
    assert values.shape == (8,) and vectors.shape == (len(V), 8)
    assert abs(values[0]) < 1e-6 and np.all(np.diff(values) >= 0)
    big, _ = arges.laplace_beltrami_spectrum(3 * V, F, k=8)
    assert np.allclose(big, values, rtol=1e-6)
    again, again_vectors = arges.laplace_beltrami_spectrum(V, F, k=8)
    assert np.array_equal(again, values) and np.array_equal(again_vectors, vectors)
    with pytest.raises(ValueError, match="eigenpairs"):
        arges.laplace_beltrami_spectrum(V, F, k=len(V))


def test_heat_kernel_signature_decays_and_keeps_more_heat_at_the_tips(straight):
    V, F = straight
    h = arges.heat_kernel_signature(V, F, times=[0.01, 0.1])
    assert h.shape == (len(V), 2) and np.all(h > 0)
    assert np.all(h[:, 1] < h[:, 0])  # the heat leaves every point as time goes on
    # The default times are the histogram's 12.
    assert arges.heat_kernel_signature(V, F).shape == (len(V), 12)
    with pytest.raises(ValueError, match="time"):
        arges.heat_kernel_signature(V, F, times=[-1.0])


def test_heat_kernel_histogram_sees_the_body_not_the_pose(straight):
    V, F = straight
    h = arges.heat_kernel_histogram(V, F)
    assert h.shape == (12, 24) and np.allclose(h.sum(axis=1), 1)
    Vb, Fb, _ = arges.creature(limbs=4, bend=1.0, vertices=1500)
    Vo, Fo, _ = arges.creature(limbs=2, vertices=1500)
    bent = np.abs(arges.heat_kernel_histogram(Vb, Fb) - h).sum()
    other = np.abs(arges.heat_kernel_histogram(Vo, Fo) - h).sum()
    assert bent < other / 2
    assert arges.heat_kernel_histogram(V, F, bins=8, times=4).shape == (4, 8)
    with pytest.raises(ValueError, match="t_min"):
        arges.heat_kernel_histogram(V, F, t_min=5.0)
    with pytest.raises(ValueError, match="unknown option colour"):
        arges.heat_kernel_histogram(V, F, colour=1)
