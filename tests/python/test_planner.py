"""covnav.Planner against the same plan made in C++, options and the plan's arrays."""

import json

import numpy as np
import pytest

import covnav

T0_S = 400.0
BOUNDS = [[-8.0, -4.0], [15.0, 14.0]]
START = [T0_S, 2.0, 2.0, 0.8, 0.5]  # t_s, x, y, theta, v: into the crowd around (5, 6)
GOAL = [8.0, 9.0]
ITERATIONS, SEED = 300, 1


def without_timings(plan_json):
    d = json.loads(plan_json)
    d.pop("timings")
    return d


def test_plan_equals_the_cpp_plan(eth_file, reference):
    out = reference("plan", eth_file, T0_S, "recommended", ITERATIONS, SEED,
                    *np.ravel(BOUNDS), *START, *GOAL, 1)
    cpp = without_timings(out[: out.index("\nagents ")])
    predictions = covnav.Predictor("recommended").predict(covnav.read_tracks(eth_file), t0=T0_S)
    world = covnav.PlanningWorld(BOUNDS)
    covnav.restart_random_seed(SEED)
    result = covnav.Planner(iterations=ITERATIONS, seed=SEED).plan(START, GOAL, predictions, world)
    assert without_timings(result.to_json()) == cpp  # every number bit for bit
    assert result.status == cpp["status"] and result.iterations == cpp["iterations"]
    traj = result.trajectory
    assert traj.shape == (len(cpp["trajectory"]), 5) and traj.dtype == np.float64
    for row, s in zip(traj, cpp["trajectory"]):
        assert list(row) == [s["t_s"], s["x_m"], s["y_m"], s["theta_rad"], s["v_mps"]]
    assert result.controls.shape == (len(traj) - 1, 2)
    np.testing.assert_array_equal(result.controls, np.array(cpp["controls"]).reshape(-1, 2))
    np.testing.assert_array_equal(result.risk_per_step, cpp["risk_per_step"])
    assert result.risk_joint == cpp["risk_joint"] and result.safe
    assert set(result.timings) >= {"total_ms", "wall_total_ms", "search_ms"}


def test_plan_without_people_reaches_the_goal_side():
    world = covnav.PlanningWorld([[0, 0], [10, 4]], [{"circle": {"center": [5, 2], "radius": 0.5}}])
    covnav.restart_random_seed(1)
    r = covnav.Planner(iterations=200).plan([0, 1, 2, 0, 0], [9, 2], None, world)
    assert r.safe and r.risk_joint == 0.0
    assert r.trajectory[-1, 1] > 1.0  # it moved towards the goal
    assert np.all(np.diff(r.trajectory[:, 0]) > 0)


def test_options_are_keywords_with_the_cpp_validation():
    p = covnav.Planner(delta=0.1, robot_radius_m=0.25, risk_temporal="any", iterations=5)
    assert p.options["delta"] == 0.1 and p.options["robot_radius_m"] == 0.25
    assert p.options["risk_temporal"] == "any" and p.options["iterations"] == 5
    assert covnav.Planner().options["delta"] == 0.05  # the C++ default
    with pytest.raises(ValueError, match=r"^delta must be in \(0, 1\), got 1.5$"):
        covnav.Planner(delta=1.5)
    with pytest.raises(ValueError, match=r"unknown planner 'astar' \(known: sst, rrt, kpiece\)"):
        covnav.Planner(algorithm="astar")
    with pytest.raises(ValueError, match="risk_temporal|shared-draw"):
        covnav.Planner(risk_temporal="sometimes")
    with pytest.raises(ValueError, match="delta: expected a number"):
        covnav.Planner(delta="0.1")
    with pytest.raises(ValueError, match="iterations: expected an integer >= 0"):
        covnav.Planner(iterations=-3)
    with pytest.raises(TypeError, match="unknown option 'speed' .*known: delta"):
        covnav.Planner(speed=1.0)


def test_bad_worlds_and_states_raise():
    with pytest.raises(ValueError, match=r"bounds: expected shape \(2, 2\)"):
        covnav.PlanningWorld([0, 0, 10, 10])
    with pytest.raises(ValueError, match="bounds: "):
        covnav.PlanningWorld([[10, 0], [0, 10]])
    with pytest.raises(ValueError, match="unknown obstacle 'cylinder'"):
        covnav.PlanningWorld([[0, 0], [10, 10]], [{"cylinder": {"center": [1, 1]}}])
    with pytest.raises(ValueError, match=r"obstacles\[0\].circle: missing 'radius'"):
        covnav.PlanningWorld([[0, 0], [10, 10]], [{"circle": {"center": [1, 1]}}])
    with pytest.raises(ValueError, match=r"obstacles\[0\]: .*radius"):
        covnav.PlanningWorld([[0, 0], [10, 10]], [{"circle": {"center": [1, 1], "radius": -1}}])
    world = covnav.PlanningWorld([[0, 0], [10, 10]])
    planner = covnav.Planner(iterations=10)
    with pytest.raises(ValueError, match=r"start: expected shape \(5,\)"):
        planner.plan([1, 1, 0, 0], [5, 5], None, world)
    with pytest.raises(ValueError, match="start: .* must be finite"):
        planner.plan([0, 1, np.nan, 0, 0], [5, 5], None, world)
    with pytest.raises(ValueError, match="predictions: expected covnav.Prediction values"):
        planner.plan([0, 1, 1, 0, 0], [5, 5], [np.zeros((12, 2))], world)
    # A start outside the map is a status, not an error (as in C++).
    assert planner.plan([0, 20, 1, 0, 0], [5, 5], None, world).status == "invalid_start"
