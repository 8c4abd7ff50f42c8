"""Bad arrays and names raise ValueError (covnav.Error for the library's own checks) with a clear
message; nothing crashes."""

import numpy as np
import pytest

import covnav

GOOD = np.array([[1, 0.0, 0.0, 0.0], [1, 0.4, 0.5, 0.0], [2, 0.4, 3.0, 1.0]])


@pytest.fixture(scope="module")
def cv():
    return covnav.Predictor("cv")


@pytest.mark.parametrize("tracks,message", [
    (np.zeros((3, 3)), r"tracks: expected shape \(N, 4\).*got \(3, 3\)"),
    (np.zeros(4), r"tracks: expected shape \(N, 4\).*got \(4,\)"),
    (np.array([[1, 0.0, np.nan, 0.0]]), r"tracks: entry 2 \(flat index\) is nan"),
    (np.array([[1, 0.0, np.inf, 0.0]]), r"tracks: entry 2 .* is inf"),
    (np.array([["a", "b", "c", "d"]]), r"tracks: expected real numbers \(float64\), got dtype <U1"),
    (np.array([[1 + 1j, 0, 0, 0]]), r"tracks: expected real numbers .*complex128"),
    ([[1, 0.0, 0.0], [1, 0.4]], r"tracks: expected an array of numbers, got list"),
    (None, "tracks: expected an array of numbers, got None"),
    (np.array([[1.5, 0.0, 0.0, 0.0]]), "tracks row 0: agent id 1.5 is not an integer"),
    (np.array([[1, 0.0, 0.0, 0.0], [1, 0.0, 1.0, 0.0]]), "agent 1 has two samples at t = 0 s"),
    ({1: np.zeros((2, 4))}, r"tracks\[1\]: expected shape \(n, 3\)"),
    ({"a": np.zeros((2, 3))}, r"tracks\['a'\]: agent ids \(the keys\) must be integers"),
    ({1.0: np.zeros((2, 3))}, r"tracks\[1.0\]: agent ids \(the keys\) must be integers"),
    ({1: np.zeros((0, 3))}, r"tracks\[1\]: the track has no sample"),
])
def test_bad_tracks(cv, tracks, message):
    with pytest.raises(ValueError, match=message):
        cv.predict(tracks)


def test_good_arrays_of_other_layouts(cv):
    # Integers, Fortran order and a strided view are converted, not refused.
    base = cv.predict(GOOD)
    for tracks in (np.asfortranarray(GOOD), np.vstack([GOOD, GOOD])[::2][:3], GOOD.tolist()):
        got = cv.predict(tracks)
        assert set(got) == set(base)
    assert set(cv.predict(np.array([[1, 0, 0, 0], [1, 1, 1, 0]]))) == {1}


def test_library_errors_are_value_errors_with_the_cpp_message():
    assert issubclass(covnav.Error, ValueError)
    with pytest.raises(covnav.Error, match="unknown predictor 'nope'"):
        covnav.Predictor("nope")
    with pytest.raises(covnav.Error, match="model set"):
        covnav.Predictor("cv", model_set="mars")
    with pytest.raises(ValueError, match="t0: expected a finite number"):
        covnav.Predictor("cv").predict(GOOD, t0=float("nan"))
    with pytest.raises(covnav.Error, match="oracle|future"):
        covnav.Predictor("sfm_gtgoal").predict(GOOD)  # an oracle: needs the true future


def test_bad_predictions():
    means = np.zeros((12, 2))
    covs = np.tile(np.eye(2), (12, 1, 1))
    with pytest.raises(ValueError, match=r"covariances: expected shape \(T, 2, 2\)"):
        covnav.Prediction(1, 0.0, 0.4, None, means, covs[:5])
    with pytest.raises(ValueError, match="dt_s: expected a finite step > 0 s"):
        covnav.Prediction(1, 0.0, 0.0, None, means, covs)
    bad = covs.copy()
    bad[3] = [[1.0, 2.0], [2.0, 1.0]]
    with pytest.raises(covnav.Error, match="SPD|positive"):
        covnav.Prediction(1, 0.0, 0.4, None, means, bad)
    with pytest.raises(ValueError, match="weights: needed"):
        covnav.Prediction(1, 0.0, 0.4, None, means[None], covs[None])
    with pytest.raises(ValueError, match="weights: step 0 has no component of weight > 0"):
        covnav.Prediction(1, 0.0, 0.4, np.zeros((1, 12)), means[None], covs[None])
