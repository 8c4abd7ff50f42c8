# univ_replace_dev: closed-loop episode set generated from univ.yaml by
#   covnav scenarios generate univ.yaml --protocol replace --part development --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace --part development, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 434 pedestrians 227 qualify; left out: 68 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 24 with an end in or beside a static obstacle or not connected, 87 with another pedestrian within 0.7 m of the start, 28 whose time limit (3.0 x length / v_max) ends after the recording. The development set: the pedestrians after the evaluation set's 100 in the seeded order.
# Static obstacles: the 344 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 2 never-entered patches of fewer than 4 cells were left free. Predicted with the split-univ models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: univ_replace_dev
map:
  bounds: {min: [-1.2, -1.2], max: [16.4, 14.9]}
  obstacles:
    - box: {center: [7.8, -0.95], half_extents: [9, 0.25]}
    - box: {center: [13.55, -0.45], half_extents: [3.25, 0.25]}
    - box: {center: [10.55, 0.05], half_extents: [0.25, 0.25]}
    - box: {center: [13.05, 0.05], half_extents: [1.25, 0.25]}
    - box: {center: [0.55, 0.3], half_extents: [1.75, 1]}
    - box: {center: [0.8, 1.55], half_extents: [2, 0.25]}
    - box: {center: [1.3, 2.05], half_extents: [2.5, 0.25]}
    - box: {center: [2.55, 2.55], half_extents: [1.25, 0.25]}
    - box: {center: [-0.7, 2.8], half_extents: [0.5, 0.5]}
    - box: {center: [-0.95, 6.05], half_extents: [0.25, 2.75]}
    - box: {center: [-0.7, 9.05], half_extents: [0.5, 0.25]}
    - box: {center: [0.55, 9.55], half_extents: [1.75, 0.25]}
    - box: {center: [0.8, 10.3], half_extents: [2, 0.5]}
    - box: {center: [0.55, 11.05], half_extents: [1.75, 0.25]}
    - box: {center: [-0.2, 11.55], half_extents: [1, 0.25]}
    - box: {center: [-0.45, 12.05], half_extents: [0.75, 0.25]}
    - box: {center: [6.3, 12.3], half_extents: [0.5, 0.5]}
    - box: {center: [16.3, 6.3], half_extents: [0.5, 6.5]}
    - box: {center: [6.3, 13.05], half_extents: [2.5, 0.25]}
    - box: {center: [-0.95, 13.05], half_extents: [0.25, 0.75]}
    - box: {center: [6.8, 13.55], half_extents: [3.5, 0.25]}
    - box: {center: [16.05, 13.3], half_extents: [0.75, 0.5]}
    - box: {center: [-0.7, 14.05], half_extents: [0.5, 0.25]}
    - box: {center: [6.55, 14.05], half_extents: [3.75, 0.25]}
    - box: {center: [15.3, 14.05], half_extents: [1.5, 0.25]}
    - box: {center: [7.8, 14.8], half_extents: [9, 0.5]}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [15.01, 7.54], goal: [12.41, 13.42], time: 0, heading: 1.905, replaces: 273, speed: 0.42}
  - {start: [9.32, 0.48], goal: [15.12, 0.89], time: 0, heading: 1.175, replaces: 22, speed: 0.32}
  - {start: [14.08, 3.2], goal: [0, 7.76], time: 0, heading: 2.86, replaces: 8, speed: 0.9}
  - {start: [6.08, 3.6], goal: [14.82, 11.21], time: 0, heading: 0.972, replaces: 3, speed: 1.2}
  - {start: [9.05, 6.04], goal: [15.2, 7.06], time: 0, heading: 0.203, replaces: 1, speed: 0.96}
  - {start: [9.79, 1.53], goal: [14.87, 1.66], time: 0, heading: 0.648, replaces: 21, speed: 0.14}
  - {start: [2.27, 6.21], goal: [15.12, 8.33], time: 0, heading: 0.546, replaces: 4, speed: 0.54}
  - {start: [13.68, 6.54], goal: [1.25, 13.6], time: 0, heading: 3.002, replaces: 5, speed: 1.2}
  - {start: [7.68, 4.7], goal: [0.25, 6.36], time: 0, heading: 2.922, replaces: 217, speed: 0}
  - {start: [10.97, 12.86], goal: [0.08, 7.97], time: 0, heading: -1.461, replaces: 25, speed: 0.53}
  - {start: [0.84, 3.95], goal: [14.87, 9.54], time: 0.4, heading: 0.361, replaces: 23, speed: 0.6}
  - {start: [15.09, 0.9], goal: [0.06, 6.5], time: 0.8, heading: 2.653, replaces: 17, speed: 1.2}
  - {start: [14.85, 4.64], goal: [0.26, 4.99], time: 2, heading: -2.818, replaces: 19, speed: 0.47}
  - {start: [0.36, 8.47], goal: [14.94, 8.98], time: 2, heading: 0.03, replaces: 75, speed: 0.51}
  - {start: [0.29, 7.76], goal: [14.6, 2.76], time: 2.4, heading: 0.028, replaces: 76, speed: 0.62}
  - {start: [14.81, 8.57], goal: [1.88, 13.69], time: 5.6, heading: 3.142, replaces: 26, speed: 1.03}
  - {start: [15.02, 1.88], goal: [0.23, 5.29], time: 6.8, heading: 2.804, replaces: 27, speed: 1.2}
  - {start: [0.35, 7.38], goal: [15.25, 7.95], time: 7.6, heading: -0.118, replaces: 77, speed: 0.62}
  - {start: [14.96, 6.48], goal: [11.02, 13.57], time: 10.4, heading: 2.171, replaces: 32, speed: 1.2}
  - {start: [7.57, 11.68], goal: [0.2, 7.98], time: 12.8, heading: -2.438, replaces: 315, speed: 0.43}
  - {start: [0.22, 4.12], goal: [15.19, 7.06], time: 25.2, heading: 0.173, replaces: 232, speed: 0.9}
  - {start: [12.96, 12.46], goal: [15.19, 4.35], time: 33.2, heading: -1.156, replaces: 340, speed: 0.19}
  - {start: [0.33, 6.71], goal: [15.15, 9.77], time: 34.4, heading: 0.19, replaces: 90, speed: 0.84}
  - {start: [14.9, 1.49], goal: [12.12, 13.04], time: 36.4, heading: 2.93, replaces: 51, speed: 1.08}
  - {start: [0.35, 7.49], goal: [14.74, 8.21], time: 36.8, heading: -0.08, replaces: 92, speed: 0.62}
  - {start: [12.33, 12.36], goal: [14.92, 5.37], time: 38.8, heading: -2.116, replaces: 341, speed: 0.45}
  - {start: [14.66, 5.79], goal: [1.35, 13.6], time: 44.8, heading: 2.799, replaces: 54, speed: 1.2}
  - {start: [15.26, 8.84], goal: [12.18, 13.57], time: 46, heading: 2.346, replaces: 313, speed: 0.75}
  - {start: [0.25, 5.8], goal: [15.17, 3.48], time: 50, heading: 0.02, replaces: 97, speed: 1.09}
  - {start: [0.34, 7.33], goal: [9.34, 11.3], time: 50.4, heading: 0.368, replaces: 98, speed: 0.76}
  - {start: [15.01, 1.36], goal: [0.39, 5.53], time: 53.2, heading: 2.952, replaces: 59, speed: 1.12}
  - {start: [7.71, 2.67], goal: [0.08, 3.59], time: 59.2, heading: 3.074, replaces: 412, speed: 0.56}
  - {start: [15.23, 6.92], goal: [0.29, 6.75], time: 61.6, heading: 2.865, replaces: 64, speed: 0.58}
  - {start: [14.73, 10.08], goal: [0.07, 8.3], time: 66.4, heading: 2.811, replaces: 237, speed: 0.92}
  - {start: [12.81, 4.18], goal: [0.22, 7.08], time: 69.2, heading: 2.919, replaces: 425, speed: 0.16}
  - {start: [14.91, 8.36], goal: [-0.02, 7.42], time: 69.6, heading: 2.938, replaces: 70, speed: 0.93}
  - {start: [1.01, 13.58], goal: [5.65, 11.07], time: 72.8, heading: -0.795, replaces: 240, speed: 0.82}
  - {start: [0.2, 7.1], goal: [14.95, 11.29], time: 79.2, heading: 0.23, replaces: 243, speed: 0.61}
  - {start: [14.91, 7.43], goal: [11.21, 12.43], time: 82, heading: 2.461, replaces: 119, speed: 1.2}
  - {start: [13.23, 12.57], goal: [0.53, 7.84], time: 86.4, heading: -2.026, replaces: 377, speed: 0.6}
  - {start: [0.3, 4.26], goal: [14.92, 4.48], time: 87.2, heading: 0.257, replaces: 246, speed: 0.8}
  - {start: [14.61, 7.22], goal: [0.01, 7.79], time: 87.6, heading: -2.821, replaces: 120, speed: 1.2}
  - {start: [14.95, 8.11], goal: [0.33, 6.94], time: 88.8, heading: -2.613, replaces: 123, speed: 1.2}
  - {start: [14.9, 6.09], goal: [0.97, 13.62], time: 89.6, heading: -3.11, replaces: 124, speed: 1.2}
  - {start: [15.04, 4.06], goal: [1.27, 13.53], time: 92.4, heading: 2.983, replaces: 131, speed: 1.2}
  - {start: [14.57, 4.95], goal: [0.63, 13.47], time: 92.4, heading: 2.971, replaces: 129, speed: 1.2}
  - {start: [0.29, 3.56], goal: [14.86, 4.54], time: 92.4, heading: 0.173, replaces: 249, speed: 0.9}
  - {start: [0.32, 3.2], goal: [9.79, 0.05], time: 93.6, heading: 0.196, replaces: 250, speed: 1.13}
  - {start: [14.98, 5.2], goal: [2.09, 13.61], time: 93.6, heading: 3.142, replaces: 134, speed: 1.17}
  - {start: [14.82, 4.29], goal: [0.28, 6.17], time: 94, heading: -3.06, replaces: 135, speed: 1.2}
  - {start: [15.24, 2.1], goal: [15.04, 11.33], time: 99.2, heading: 1.712, replaces: 386, speed: 1.03}
  - {start: [15.03, 5.25], goal: [0.13, 6.19], time: 99.6, heading: 2.531, replaces: 139, speed: 1.2}
  - {start: [0.03, 6.79], goal: [15.08, 11.1], time: 100, heading: 0.486, replaces: 253, speed: 1.08}
  - {start: [15.08, 5.93], goal: [0.44, 6.38], time: 101.2, heading: 2.937, replaces: 141, speed: 1.12}
  - {start: [0.23, 7.35], goal: [8.42, 9.78], time: 106.8, heading: 0.164, replaces: 257, speed: 0.67}
  - {start: [13.17, 12.36], goal: [0.5, 7.68], time: 108.8, heading: -2.355, replaces: 143, speed: 0.69}
  - {start: [13.08, 12.65], goal: [0.19, 7.01], time: 110.4, heading: -2.59, replaces: 145, speed: 0.86}
  - {start: [10.47, 12.79], goal: [14.92, 3.84], time: 113.2, heading: -0.711, replaces: 354, speed: 0.84}
  - {start: [15.01, 1.47], goal: [0.15, 4.92], time: 113.6, heading: 3.042, replaces: 147, speed: 1.12}
  - {start: [14.73, 1.81], goal: [0.27, 7.12], time: 118, heading: 2.685, replaces: 149, speed: 1.2}
  - {start: [14.61, 0.87], goal: [0.3, 6.63], time: 118, heading: 2.675, replaces: 148, speed: 1.2}
  - {start: [14.96, 9.42], goal: [11.33, 13.5], time: 119.2, heading: 2.501, replaces: 387, speed: 1.04}
  - {start: [14.83, 9.8], goal: [11.02, 13.67], time: 121.6, heading: 3.071, replaces: 389, speed: 0.77}
  - {start: [13.91, 12.09], goal: [14.84, 4.41], time: 121.6, heading: -0.987, replaces: 391, speed: 0.18}
  - {start: [14.61, 3.75], goal: [0.22, 5.79], time: 124.4, heading: 2.869, replaces: 152, speed: 1.2}
  - {start: [7.21, 11.11], goal: [0.22, 6.83], time: 124.8, heading: -2.674, replaces: 330, speed: 0.39}
  - {start: [14.46, 2.56], goal: [0.32, 5.18], time: 124.8, heading: 3.004, replaces: 153, speed: 1.2}
  - {start: [0.52, 6.1], goal: [14.94, 9.69], time: 127.2, heading: 0.146, replaces: 260, speed: 0.76}
  - {start: [14.99, 5.94], goal: [13.05, 12.63], time: 129.2, heading: 2.276, replaces: 157, speed: 1.1}
  - {start: [14.67, 7.18], goal: [1.58, 13.62], time: 129.2, heading: -2.871, replaces: 156, speed: 0.95}
  - {start: [0.33, 5.53], goal: [7.73, 5.71], time: 129.6, heading: 0.126, replaces: 261, speed: 0.85}
  - {start: [14.86, 9.8], goal: [11.28, 13.25], time: 130, heading: 2.348, replaces: 393, speed: 0.75}
  - {start: [4.94, -0.14], goal: [0.22, 4.93], time: 130.8, heading: 1.319, replaces: 415, speed: 0.62}
  - {start: [5.76, -0.16], goal: [0.15, 5.73], time: 130.8, heading: 1.425, replaces: 416, speed: 0.43}
  - {start: [14.93, 6.74], goal: [1, 13.66], time: 131.2, heading: -2.724, replaces: 158, speed: 1.2}
  - {start: [11.31, 13.56], goal: [15.05, 2.82], time: 137.6, heading: -1.227, replaces: 359, speed: 0.81}
  - {start: [15.09, 6.1], goal: [15.17, 11.16], time: 138.4, heading: 1.666, replaces: 397, speed: 0.91}
  - {start: [0.21, 7.26], goal: [14.87, 8.75], time: 140.8, heading: 0.309, replaces: 166, speed: 0.58}
  - {start: [0.33, 5.58], goal: [15.02, 9.35], time: 143.6, heading: 0.568, replaces: 167, speed: 1.2}
  - {start: [7.35, 11.91], goal: [14.99, 3.39], time: 144.8, heading: -2.027, replaces: 333, speed: 0.34}
  - {start: [14.74, 7.4], goal: [10.42, 6.81], time: 146, heading: 3.079, replaces: 279, speed: 0.47}
  - {start: [0.13, 7.05], goal: [12.06, 13.49], time: 148, heading: 0.374, replaces: 169, speed: 0.86}
  - {start: [14.86, 3.85], goal: [0.19, 3.65], time: 148.4, heading: -3.07, replaces: 282, speed: 1.15}
  - {start: [14.8, 9.77], goal: [11.97, 13.5], time: 148.8, heading: 2.969, replaces: 399, speed: 0.99}
  - {start: [0.29, 4.32], goal: [14.92, 2.84], time: 149.6, heading: 0.115, replaces: 170, speed: 1.04}
  - {start: [14.84, 8.52], goal: [13.06, 13.66], time: 151.6, heading: 2.293, replaces: 284, speed: 0.54}
  - {start: [0.21, 4.73], goal: [15.1, 3.85], time: 155.2, heading: 0.067, replaces: 174, speed: 0.82}
  - {start: [14.44, 12.51], goal: [1.03, 13.55], time: 155.6, heading: -1.604, replaces: 362, speed: 0.47}
  - {start: [14.64, 5.27], goal: [1.05, 13.51], time: 160, heading: 3.142, replaces: 177, speed: 1.2}
  - {start: [14.61, 6.94], goal: [0.38, 3.37], time: 160.8, heading: -2.362, replaces: 287, speed: 1.2}
  - {start: [0.26, 4.67], goal: [11.64, 13.59], time: 164.8, heading: 0.286, replaces: 181, speed: 0.87}
  - {start: [14.59, 7.71], goal: [1.61, 13.47], time: 166.4, heading: 2.885, replaces: 182, speed: 1.2}
  - {start: [0.33, 4.69], goal: [15, 1.45], time: 168.4, heading: 0.249, replaces: 183, speed: 0.89}
  - {start: [0.24, 5.85], goal: [14.84, 6.47], time: 170, heading: 0.118, replaces: 186, speed: 1.2}
  - {start: [14.77, 4.01], goal: [0.42, 5.99], time: 170, heading: -3.082, replaces: 185, speed: 1.2}
  - {start: [15.16, 3.93], goal: [12.59, 13.59], time: 171.2, heading: 1.773, replaces: 188, speed: 1.2}
  - {start: [14.8, 6.41], goal: [9.82, 11.27], time: 182.8, heading: 2.47, replaces: 196, speed: 1.2}
  - {start: [14.96, 7.25], goal: [9.82, 11.82], time: 182.8, heading: 2.608, replaces: 197, speed: 1.2}
  - {start: [14.84, 0.56], goal: [11.11, 5.78], time: 197.2, heading: 2.293, replaces: 207, speed: 0.93}
  - {start: [5.11, 11.82], goal: [10.68, 12.45], time: 200.4, heading: -1.465, replaces: 337, speed: 0.63}
delta: 0.05
predictor: {name: cv, model_set: univ}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: univ/test/students003.txt
