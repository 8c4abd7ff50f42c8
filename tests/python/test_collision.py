"""covnav.disc_probability and its bounds against the C++ functions, and their broadcasting."""

import subprocess

import numpy as np
import pytest

import covnav

CASES = [  # mean, cov (xx, xy, yy), point, radius
    ((0.0, 0.0), (0.25, 0.05, 0.16), (0.8, 0.2), 0.6),
    ((1.0, -2.0), (0.04, 0.0, 0.09), (1.1, -1.9), 0.3),
    ((3.0, 1.0), (2.0, -0.9, 0.8), (0.0, 0.0), 0.6),
    ((0.0, 0.0), (1e-6, 0.0, 1e-6), (0.5, 0.0), 0.5),
]


def cov_matrix(c):
    return np.array([[c[0], c[1]], [c[1], c[2]]])


@pytest.mark.parametrize("mean,cov,point,radius", CASES)
def test_equal_to_the_cpp_values(mean, cov, point, radius, reference):
    out = reference("risk", *map(repr, (*mean, *cov, *point, radius)))
    exact, half_plane, annulus = map(float, out.split())
    args = (np.array(mean), cov_matrix(cov), np.array(point), radius)
    assert covnav.disc_probability(*args) == exact
    assert covnav.half_plane_bound(*args) == half_plane
    assert covnav.annulus_bound(*args) == annulus
    assert exact <= half_plane + 1e-12 and exact <= annulus + 1e-12


def test_equal_to_covnav_risk(cli):
    out = subprocess.run([cli, "risk", "--mean", "0,0", "--cov", "0.25,0.05,0.16", "--point",
                          "0.8,0.2", "--radius", "0.6"], check=True, capture_output=True, text=True)
    p = covnav.disc_probability([0, 0], [[0.25, 0.05], [0.05, 0.16]], [0.8, 0.2], 0.6)
    assert abs(p - float(out.stdout)) <= 1e-11  # the CLI prints 12 significant digits


def test_vectorised_with_broadcasting():
    rng = np.random.default_rng(1)
    means = rng.normal(size=(4, 3, 2))
    a = rng.normal(size=(4, 3, 2, 2))
    covs = a @ np.swapaxes(a, -1, -2) + 0.1 * np.eye(2)
    point = np.array([0.3, -0.2])  # broadcast against every (4, 3) entry
    radii = np.array([0.2, 0.5, 1.0])  # along the last batch axis
    p = covnav.disc_probability(means, covs, point, radii)
    assert p.shape == (4, 3) and p.dtype == np.float64
    for i in range(4):
        for j in range(3):
            assert p[i, j] == covnav.disc_probability(means[i, j], covs[i, j], point, radii[j])
    assert isinstance(covnav.disc_probability([0, 0], np.eye(2), [0, 0], 0.5), float)


def test_bad_input_raises_value_error():
    with pytest.raises(ValueError, match="cov: expected shape"):
        covnav.disc_probability([0, 0], [1, 0, 0, 1], [0, 0], 0.5)
    with pytest.raises(ValueError, match="mean: .* must be finite"):
        covnav.disc_probability([np.nan, 0], np.eye(2), [0, 0], 0.5)
    with pytest.raises(ValueError, match="not SPD|positive"):
        covnav.disc_probability([0, 0], [[1, 2], [2, 1]], [0, 0], 0.5)
    with pytest.raises(ValueError, match="radius"):
        covnav.disc_probability([0, 0], np.eye(2), [0, 0], -1.0)
    with pytest.raises(ValueError, match="point: expected real numbers"):
        covnav.disc_probability([0, 0], np.eye(2), ["a", "b"], 0.5)
    with pytest.raises(ValueError, match="broadcast"):
        covnav.disc_probability(np.zeros((3, 2)), np.eye(2), np.zeros((4, 2)), 0.5)
