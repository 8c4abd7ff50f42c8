"""covnav.NavigationLoop: cycles through a synthetic crowd, commands, the promise, options."""

import gc

import numpy as np
import pytest

import covnav

GOAL = [14.0, 7.5]
PERIOD_S = 0.4


def make_loop(**options):
    # The world and predictor go out of scope here: the loop keeps them alive.
    world = covnav.PlanningWorld([[-1.0, -1.0], [16.0, 16.0]])
    return covnav.NavigationLoop(world, covnav.Predictor("cv"), **options)


def test_cycles_through_a_synthetic_crowd():
    crowd = covnav.synthetic_recording(agents=8, seed=2)
    loop = make_loop(iterations=150)
    gc.collect()
    robot = np.array([3.2, 1.0, 7.5, 0.0, 0.0])  # t_s, x, y, theta, v
    cycles = 10
    for _ in range(cycles):
        t = robot[0]
        tracks = crowd[crowd[:, 1] <= t + 1e-9]
        c = loop.cycle(tracks, robot, GOAL)
        assert c.t_s == t and c.observed == len(c.predictions)
        now = {int(i) for i in tracks[tracks[:, 1] > t - 1e-6, 0]}
        recent = {int(i) for i in tracks[tracks[:, 1] > t - PERIOD_S - 1e-6, 0]}
        assert now <= set(c.predictions) <= recent  # the agents the tracker holds
        assert c.plan.trajectory[0, 0] == t and c.prediction_ms >= 0.0
        v, omega = loop.command_at(c.plan, t + 0.2)
        assert 0.0 <= v <= 1.2 + 1e-9 and abs(omega) <= 1.5 + 1e-9
        a, _ = loop.control_at(c.plan, t + 0.2, robot)
        assert np.isfinite(a)
        # The robot executes one period of the plan (standing at its end if it ends sooner).
        traj = c.plan.trajectory
        row = traj[min(np.searchsorted(traj[:, 0], t + PERIOD_S - 1e-9), len(traj) - 1)].copy()
        row[0] = t + PERIOD_S
        robot = row
    loop.settle(robot[0])
    assert 0.0 < loop.promised <= cycles * 0.05  # each executed part is within its plan's delta
    assert robot[1] > 3.0  # it made progress towards the goal


def test_loop_options_are_keywords_with_the_cpp_validation():
    loop = make_loop(period_s=0.5, delta=0.1)
    assert loop.options["period_s"] == 0.5 and loop.options["delta"] == 0.1
    assert loop.options["controller"] == "planner"
    assert loop.options["reveal_each_step"] is False
    assert make_loop(reveal_each_step=True).options["reveal_each_step"] is True
    with pytest.raises(ValueError, match="period"):
        make_loop(period_s=0.0)
    with pytest.raises(ValueError, match=r"^delta must be in \(0, 1\), got 2$"):
        make_loop(delta=2.0)
    with pytest.raises(TypeError, match="unknown option 'rate_hz'"):
        make_loop(rate_hz=10)
    with pytest.raises(ValueError, match="robot: expected shape"):
        make_loop(iterations=10).cycle(np.zeros((0, 4)), [0.0, 1.0, 1.0], GOAL)


def test_loop_without_predictor_plans_on_the_map():
    world = covnav.PlanningWorld([[0.0, 0.0], [10.0, 4.0]])
    loop = covnav.NavigationLoop(world, None, iterations=100)
    c = loop.cycle(np.zeros((0, 4)), [0.0, 1.0, 2.0, 0.0, 0.0], [9.0, 2.0])
    assert c.predictions == {} and c.plan.safe


def test_an_online_predictor_learns_from_what_the_loop_watched_before_the_drive():
    crowd = covnav.synthetic_recording(agents=8, seed=2)
    world = covnav.PlanningWorld([[-1.0, -1.0], [16.0, 16.0]])
    loop = covnav.NavigationLoop(world, covnav.Predictor("cv_aci"), iterations=50)
    for k in range(1, 26):  # 0.4 .. 10.0 s, before the drive
        t = 0.4 * k
        loop.watch(crowd[crowd[:, 1] <= t + 1e-9], t)
    assert loop.watched_steps == 25
    assert loop.revealed_predictions > 0  # predictions from t0 <= 5.2 s have matured
    robot = np.array([10.4, 1.0, 7.5, 0.0, 0.0])
    loop.cycle(crowd[crowd[:, 1] <= robot[0] + 1e-9], robot, GOAL)
    with pytest.raises(ValueError, match="before the first cycle"):
        loop.watch(crowd[crowd[:, 1] <= 10.8 + 1e-9], 10.8)
