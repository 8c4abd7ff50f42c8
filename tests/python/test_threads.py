"""The GIL is released while covnav predicts and plans: other Python threads run meanwhile, and
two planners in two threads plan at the same time."""

import threading
import time

import covnav

WORLD_BOUNDS = [[0.0, 0.0], [15.0, 15.0]]
START = [100.0, 0.5, 7.5, 0.0, 0.8]
GOAL = [14.5, 7.5]


def crowd_predictions():
    return covnav.Predictor("cv").predict(covnav.synthetic_walkers(agents=10), t0=100.0)


def ticks_during(call):
    """Runs call() while a Python thread counts its wake-ups; returns (ticks during, result)."""
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=ticker)
    thread.start()
    time.sleep(0.01)
    begin = time.perf_counter()
    result = call()
    end = time.perf_counter()
    stop.set()
    thread.join()
    return sum(begin < t < end for t in ticks), end - begin, result


def test_python_threads_run_while_covnav_plans_and_predicts():
    world = covnav.PlanningWorld(WORLD_BOUNDS)
    predictions = crowd_predictions()
    planner = covnav.Planner(iterations=3000)
    ticks, seconds, result = ticks_during(lambda: planner.plan(START, GOAL, predictions, world))
    assert result.iterations > 0
    # A held GIL lets the ticker run at most once (a switch interval) during the call.
    assert seconds > 0.05, "the plan is too short to tell"
    assert ticks >= 5, f"{ticks} ticks in {seconds:.3f} s of planning: is the GIL held?"
    predictor = covnav.Predictor("recommended")
    rows = covnav.synthetic_walkers(agents=300)
    ticks, seconds, result = ticks_during(lambda: predictor.predict(rows, t0=100.0))
    assert len(result) == 300
    assert seconds > 0.02, "the prediction is too short to tell"
    assert ticks >= 5, f"{ticks} ticks in {seconds:.3f} s of prediction: is the GIL held?"


def test_two_planners_plan_concurrently():
    world = covnav.PlanningWorld(WORLD_BOUNDS)
    predictions = crowd_predictions()
    planners = [covnav.Planner(iterations=8000) for _ in range(2)]
    spans, results = [None, None], [None, None]
    started = threading.Event()

    def work(i):
        begin = time.perf_counter()
        results[i] = planners[i].plan(START, GOAL, predictions, world)
        spans[i] = (begin, time.perf_counter())

    def first():
        started.set()
        work(0)

    thread = threading.Thread(target=first)
    thread.start()
    started.wait()
    time.sleep(0.05)  # the first thread is inside plan() by now
    work(1)  # with the GIL held by the first plan this line would wait for its end
    thread.join()
    assert all(r is not None and r.iterations > 0 for r in results)
    assert spans[0][1] - spans[0][0] > 0.1, "the plan is too short to tell"
    assert spans[1][0] < spans[0][1], f"the second plan began after the first ended: {spans}"
