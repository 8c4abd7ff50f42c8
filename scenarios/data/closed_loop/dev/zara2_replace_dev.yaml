# zara2_replace_dev: closed-loop episode set generated from zara2.yaml by
#   covnav scenarios generate zara2.yaml --protocol replace --part development --episodes 100 --seed 1
# 7 closed-loop episodes (covnav scenarios generate --protocol replace --part development, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 204 pedestrians 107 qualify; left out: 6 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 52 with an end in or beside a static obstacle or not connected, 23 with another pedestrian within 0.7 m of the start, 16 whose time limit (3.0 x length / v_max) ends after the recording. The development set: the pedestrians after the evaluation set's 100 in the seeded order.
# Static obstacles: the 554 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 1 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara2 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara2_replace_dev
map:
  bounds: {min: [-1.4, -1.3], max: [16.6, 14.9]}
  obstacles:
    - box: {center: [7.6, -1.05], half_extents: [9, 0.25]}
    - box: {center: [-0.65, -0.55], half_extents: [0.75, 0.25]}
    - box: {center: [4.35, -0.55], half_extents: [3.25, 0.25]}
    - box: {center: [9.85, -0.55], half_extents: [0.25, 0.25]}
    - box: {center: [10.85, -0.55], half_extents: [0.25, 0.25]}
    - box: {center: [2.6, -0.05], half_extents: [1, 0.25]}
    - box: {center: [5.35, -0.05], half_extents: [0.75, 0.25]}
    - box: {center: [2.85, 0.7], half_extents: [0.75, 0.5]}
    - box: {center: [5.35, 0.7], half_extents: [0.25, 0.5]}
    - box: {center: [3.1, 1.45], half_extents: [1, 0.25]}
    - box: {center: [3.35, 1.95], half_extents: [0.75, 0.25]}
    - box: {center: [14.35, 0.7], half_extents: [2.25, 1.5]}
    - box: {center: [3.6, 2.45], half_extents: [1, 0.25]}
    - box: {center: [-0.9, 1.45], half_extents: [0.5, 1.75]}
    - box: {center: [3.35, 2.95], half_extents: [0.75, 0.25]}
    - box: {center: [13.35, 2.7], half_extents: [0.75, 0.5]}
    - box: {center: [16.1, 2.7], half_extents: [0.5, 0.5]}
    - box: {center: [16.35, 4.7], half_extents: [0.25, 1.5]}
    - box: {center: [16.1, 6.45], half_extents: [0.5, 0.25]}
    - box: {center: [-1.15, 5.45], half_extents: [0.25, 2.25]}
    - box: {center: [16.35, 7.45], half_extents: [0.25, 0.75]}
    - box: {center: [10.85, 8.45], half_extents: [0.75, 0.25]}
    - box: {center: [3.6, 9.45], half_extents: [2, 0.25]}
    - box: {center: [7.85, 9.45], half_extents: [1.25, 0.25]}
    - box: {center: [5.1, 9.95], half_extents: [4, 0.25]}
    - box: {center: [-0.9, 9.2], half_extents: [0.5, 1.5]}
    - box: {center: [4.85, 10.45], half_extents: [4.25, 0.25]}
    - box: {center: [16.1, 9.45], half_extents: [0.5, 1.25]}
    - box: {center: [11.1, 9.95], half_extents: [1, 1.25]}
    - box: {center: [3.85, 11.7], half_extents: [5.25, 1]}
    - box: {center: [11.35, 11.95], half_extents: [1.25, 0.75]}
    - box: {center: [15.6, 11.7], half_extents: [1, 1]}
    - box: {center: [5.35, 13.45], half_extents: [6.75, 0.75]}
    - box: {center: [15.35, 13.45], half_extents: [1.25, 0.75]}
    - box: {center: [5.85, 14.45], half_extents: [7.25, 0.25]}
    - box: {center: [15.1, 14.45], half_extents: [1.5, 0.25]}
    - box: {center: [7.6, 14.95], half_extents: [9, 0.25]}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [0.13, 4.09], goal: [15.41, 4.52], time: 15.6, heading: 0.189, replaces: 9, speed: 1.2}
  - {start: [15.15, 4.34], goal: [0.03, 4.65], time: 49.2, heading: 3.092, replaces: 29, speed: 1.2}
  - {start: [0.25, 4.24], goal: [15.27, 4.44], time: 132.8, heading: -0.034, replaces: 65, speed: 1.2}
  - {start: [15.22, 5.44], goal: [-0.3, 5.48], time: 180, heading: -3.122, replaces: 79, speed: 1.2}
  - {start: [0.11, 5.7], goal: [15.07, 5.6], time: 311.2, heading: 0.187, replaces: 156, speed: 1.1}
  - {start: [0.3, 4.11], goal: [15.05, 6.41], time: 367.2, heading: 0.027, replaces: 180, speed: 1.19}
  - {start: [14.92, 6.79], goal: [-0.25, 6.43], time: 379.6, heading: 2.946, replaces: 185, speed: 1.2}
delta: 0.05
predictor: {name: cv, model_set: zara2}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara2/test/crowds_zara02.txt
