"""covnav.Predictor against `covnav predict` on the same tracks, and the prediction arrays."""

import json
import subprocess

import numpy as np
import pytest

import covnav

T0_S = 400.0  # biwi_eth at frame 10000: 11 agents observed


def cli_predictions(cli, predictor, tracks_file, t0_s, tmp_path):
    out = tmp_path / f"{predictor}.jsonl"
    subprocess.run([cli, "predict", "--predictor", predictor, "--tracks", tracks_file,
                    "--t0", repr(t0_s), "--out", str(out)], check=True, capture_output=True)
    return [json.loads(line) for line in out.read_text().splitlines()]


def test_predictors_lists_the_registry():
    names = covnav.predictors()
    assert {"cv", "recommended", "covnet_gsm", "covnet_mix"} <= set(names)


# covnet_gsm (recommended) is a scale mixture of Gaussians; covnet_mix a mixture of several.
@pytest.mark.parametrize("name", ["recommended", "covnet_mix", "cv"])
def test_predict_equals_the_cli(name, cli, eth_file, tmp_path):
    expected = cli_predictions(cli, name, eth_file, T0_S, tmp_path)
    got = covnav.Predictor(name).predict(covnav.read_tracks(eth_file), t0=T0_S)
    assert [r["agent_id"] for r in expected] == list(got)
    for record in expected:
        p = got[record["agent_id"]]
        assert p.agent_id == record["agent_id"]
        assert p.t0_s == record["t0_s"] and p.dt_s == record["dt_s"]
        steps = record["steps"]
        K = max(len(s["weights"]) for s in steps)
        assert p.weights.shape == (K, len(steps))
        assert p.means.shape == (K, len(steps), 2)
        assert p.covariances.shape == (K, len(steps), 2, 2)
        np.testing.assert_allclose(p.times, [s["t_s"] for s in steps], rtol=0, atol=1e-12)
        for t, s in enumerate(steps):
            k = len(s["weights"])
            np.testing.assert_allclose(p.weights[:k, t], s["weights"], rtol=0, atol=1e-12)
            np.testing.assert_allclose(p.means[:k, t], s["means"], rtol=0, atol=1e-12)
            np.testing.assert_allclose(p.covariances[:k, t], s["covariances"], rtol=0, atol=1e-12)
            assert np.all(p.weights[k:, t] == 0.0)


def test_dict_tracks_and_shuffled_rows_predict_the_same(eth_file):
    rows = covnav.read_tracks(eth_file)
    rows = rows[rows[:, 1] <= T0_S]
    predictor = covnav.Predictor("cv")
    expected = predictor.predict(rows, t0=T0_S)
    shuffled = rows[np.random.default_rng(3).permutation(len(rows))]
    by_agent = {np.int64(i): rows[rows[:, 0] == i][:, 1:] for i in np.unique(rows[:, 0])}
    for tracks in (shuffled, by_agent):
        got = predictor.predict(tracks, t0=T0_S)
        assert set(got) == set(expected)
        for agent, p in expected.items():
            np.testing.assert_array_equal(got[agent].means, p.means)
            np.testing.assert_array_equal(got[agent].covariances, p.covariances)
    # t0 defaults to the latest sample.
    default = predictor.predict(rows)
    assert next(iter(default.values())).t0_s == rows[:, 1].max()


def test_nobody_observed_gives_no_prediction():
    predictor = covnav.Predictor("cv")
    assert predictor.predict(np.zeros((0, 4))) == {}
    # The only track ended long before t0.
    assert predictor.predict(np.array([[1, 0.0, 0, 0], [1, 0.4, 0.5, 0]]), t0=100.0) == {}


def test_a_prediction_round_trips_through_its_arrays():
    rows = np.array([[7, 0.0, 0.0, 0.0], [7, 0.4, 0.5, 0.1], [7, 0.8, 1.0, 0.2]])
    p = covnav.Predictor("cv").predict(rows)[7]
    q = covnav.Prediction(p.agent_id, p.t0_s, p.dt_s, p.weights, p.means, p.covariances)
    np.testing.assert_array_equal(q.means, p.means)
    np.testing.assert_array_equal(q.covariances, p.covariances)
    np.testing.assert_array_equal(q.times, p.times)
    # The Gaussian shorthand: no weights, means (T, 2), covariances (T, 2, 2).
    g = covnav.Prediction(3, 0.0, 0.4, None, p.means[0], p.covariances[0])
    assert g.weights.shape == (1, p.horizon) and np.all(g.weights == 1.0)
    # Padding (weight 0, NaN) is left out again.
    w = np.vstack([p.weights, np.zeros_like(p.weights)])
    mu = np.concatenate([p.means, np.full_like(p.means, np.nan)])
    cov = np.concatenate([p.covariances, np.full_like(p.covariances, np.nan)])
    padded = covnav.Prediction(7, p.t0_s, p.dt_s, w, mu, cov)
    assert padded.weights.shape == p.weights.shape
