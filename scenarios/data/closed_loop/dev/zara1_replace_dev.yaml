# zara1_replace_dev: closed-loop episode set generated from zara1.yaml by
#   covnav scenarios generate zara1.yaml --protocol replace --part development --episodes 100 --seed 1
# 4 closed-loop episodes (covnav scenarios generate --protocol replace --part development, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 148 pedestrians 104 qualify; left out: 1 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 25 with an end in or beside a static obstacle or not connected, 12 with another pedestrian within 0.7 m of the start, 6 whose time limit (3.0 x length / v_max) ends after the recording. The development set: the pedestrians after the evaluation set's 100 in the seeded order.
# Static obstacles: the 550 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara1 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara1_replace_dev
map:
  bounds: {min: [-1.1, -1.4], max: [16.5, 13.4]}
  obstacles:
    - box: {center: [7.9, -1.15], half_extents: [9, 0.25]}
    - box: {center: [2.65, -0.65], half_extents: [3.75, 0.25]}
    - box: {center: [9.9, -0.65], half_extents: [0.5, 0.25]}
    - box: {center: [14.15, -0.65], half_extents: [2.75, 0.25]}
    - box: {center: [10.15, -0.15], half_extents: [0.25, 0.25]}
    - box: {center: [14.4, -0.15], half_extents: [2.5, 0.25]}
    - box: {center: [-0.85, 0.1], half_extents: [0.25, 0.5]}
    - box: {center: [3.65, 0.1], half_extents: [2.75, 0.5]}
    - box: {center: [-0.6, 0.85], half_extents: [0.5, 0.25]}
    - box: {center: [8.15, 0.85], half_extents: [0.25, 0.25]}
    - box: {center: [14.65, 0.6], half_extents: [2.25, 0.5]}
    - box: {center: [-0.35, 1.35], half_extents: [0.75, 0.25]}
    - box: {center: [3.65, 1.1], half_extents: [2.25, 0.5]}
    - box: {center: [7.9, 1.35], half_extents: [0.5, 0.25]}
    - box: {center: [14.9, 1.35], half_extents: [2, 0.25]}
    - box: {center: [3.65, 1.85], half_extents: [1.75, 0.25]}
    - box: {center: [7.9, 1.85], half_extents: [1, 0.25]}
    - box: {center: [13.9, 1.85], half_extents: [0.5, 0.25]}
    - box: {center: [16.15, 1.85], half_extents: [0.75, 0.25]}
    - box: {center: [16.4, 3.6], half_extents: [0.5, 1.5]}
    - box: {center: [16.15, 5.35], half_extents: [0.75, 0.25]}
    - box: {center: [10.9, 6.85], half_extents: [0.5, 0.25]}
    - box: {center: [10.4, 7.35], half_extents: [1.5, 0.25]}
    - box: {center: [16.4, 6.6], half_extents: [0.5, 1]}
    - box: {center: [9.15, 7.85], half_extents: [2.25, 0.25]}
    - box: {center: [16.15, 7.85], half_extents: [0.75, 0.25]}
    - box: {center: [6.4, 8.6], half_extents: [5, 0.5]}
    - box: {center: [-0.85, 5.85], half_extents: [0.25, 4.25]}
    - box: {center: [6.15, 9.6], half_extents: [5.25, 0.5]}
    - box: {center: [15.65, 9.85], half_extents: [1.25, 1.75]}
    - box: {center: [15.4, 12.1], half_extents: [1.5, 0.5]}
    - box: {center: [5.15, 11.6], half_extents: [6.25, 1.5]}
    - box: {center: [14.9, 12.85], half_extents: [2, 0.25]}
    - box: {center: [7.9, 13.35], half_extents: [9, 0.25]}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [8.71, 4.42], goal: [0.06, 3.17], time: 0, heading: -2.996, replaces: 5, speed: 0.89}
  - {start: [0.27, 8.3], goal: [15.27, 4.62], time: 24.4, heading: -1.2, replaces: 19, speed: 0.54}
  - {start: [0.16, 6.41], goal: [0.15, 2.34], time: 25.2, heading: -0.54, replaces: 20, speed: 0.8}
  - {start: [15, 4.39], goal: [0.09, 5.47], time: 146, heading: 2.772, replaces: 59, speed: 1.2}
delta: 0.05
predictor: {name: cv, model_set: zara1}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara1/test/crowds_zara01.txt
