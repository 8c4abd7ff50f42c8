# eth_replace_dev: closed-loop episode set generated from eth.yaml by
#   covnav scenarios generate eth.yaml --protocol replace --part development --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace --part development, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 360 pedestrians 263 qualify; left out: 36 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 14 with an end in or beside a static obstacle or not connected, 27 with another pedestrian within 0.7 m of the start, 20 whose time limit (3.0 x length / v_max) ends after the recording. The development set: the pedestrians after the evaluation set's 100 in the seeded order.
# Static obstacles: the 1049 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-eth models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: eth_replace_dev
map:
  bounds: {min: [-8.7, -4.2], max: [15.4, 14.2]}
  obstacles:
    - box: {center: [3.55, -3.95], half_extents: [12.25, 0.25]}
    - box: {center: [-6.7, -3.45], half_extents: [2, 0.25]}
    - box: {center: [6.05, -3.45], half_extents: [9.75, 0.25]}
    - box: {center: [6.3, -2.95], half_extents: [9.5, 0.25]}
    - box: {center: [6.55, -2.2], half_extents: [9.25, 0.5]}
    - box: {center: [6.8, -1.45], half_extents: [9, 0.25]}
    - box: {center: [7.05, -0.95], half_extents: [8.75, 0.25]}
    - box: {center: [7.55, -0.45], half_extents: [8.25, 0.25]}
    - box: {center: [8.05, 0.05], half_extents: [7.75, 0.25]}
    - box: {center: [-6.95, -1.2], half_extents: [1.75, 2]}
    - box: {center: [8.3, 0.55], half_extents: [7.5, 0.25]}
    - box: {center: [9.05, 1.05], half_extents: [6.75, 0.25]}
    - box: {center: [-7.45, 1.3], half_extents: [1.25, 0.5]}
    - box: {center: [10.05, 1.55], half_extents: [5.75, 0.25]}
    - box: {center: [12.05, 2.05], half_extents: [3.75, 0.25]}
    - box: {center: [-6.95, 2.3], half_extents: [1.75, 0.5]}
    - box: {center: [11.05, 2.55], half_extents: [1.25, 0.25]}
    - box: {center: [14.55, 2.55], half_extents: [1.25, 0.25]}
    - box: {center: [-7.95, 3.05], half_extents: [0.75, 0.25]}
    - box: {center: [11.55, 3.05], half_extents: [0.25, 0.25]}
    - box: {center: [14.8, 3.55], half_extents: [1, 0.75]}
    - box: {center: [-8.45, 4.05], half_extents: [0.25, 0.75]}
    - box: {center: [15.05, 4.55], half_extents: [0.75, 0.25]}
    - box: {center: [-7.95, 5.55], half_extents: [0.75, 0.75]}
    - box: {center: [15.3, 5.55], half_extents: [0.5, 0.75]}
    - box: {center: [-7.7, 6.55], half_extents: [1, 0.25]}
    - box: {center: [15.05, 6.8], half_extents: [0.75, 0.5]}
    - box: {center: [-7.95, 7.3], half_extents: [0.75, 0.5]}
    - box: {center: [14.8, 7.55], half_extents: [1, 0.25]}
    - box: {center: [14.55, 8.05], half_extents: [1.25, 0.25]}
    - box: {center: [10.05, 8.55], half_extents: [0.75, 0.25]}
    - box: {center: [13.8, 8.55], half_extents: [2, 0.25]}
    - box: {center: [-7.7, 8.55], half_extents: [1, 0.75]}
    - box: {center: [7.05, 9.05], half_extents: [0.25, 0.25]}
    - box: {center: [12.3, 9.05], half_extents: [3.5, 0.25]}
    - box: {center: [-6.95, 9.55], half_extents: [1.75, 0.25]}
    - box: {center: [9.55, 9.55], half_extents: [6.25, 0.25]}
    - box: {center: [-6.45, 10.05], half_extents: [2.25, 0.25]}
    - box: {center: [8.55, 10.05], half_extents: [7.25, 0.25]}
    - box: {center: [8.05, 10.55], half_extents: [7.75, 0.25]}
    - box: {center: [-6.2, 10.8], half_extents: [2.5, 0.5]}
    - box: {center: [7.55, 11.05], half_extents: [8.25, 0.25]}
    - box: {center: [-6.45, 11.55], half_extents: [2.25, 0.25]}
    - box: {center: [7.3, 11.55], half_extents: [8.5, 0.25]}
    - box: {center: [-6.95, 12.05], half_extents: [1.75, 0.25]}
    - box: {center: [7.05, 12.05], half_extents: [8.75, 0.25]}
    - box: {center: [-7.2, 12.55], half_extents: [1.5, 0.25]}
    - box: {center: [-6.95, 13.05], half_extents: [1.75, 0.25]}
    - box: {center: [-3.95, 13.05], half_extents: [0.25, 0.25]}
    - box: {center: [6.8, 12.8], half_extents: [9, 0.5]}
    - box: {center: [-6.2, 13.55], half_extents: [2.5, 0.25]}
    - box: {center: [6.55, 13.55], half_extents: [9.25, 0.25]}
    - box: {center: [3.55, 14.05], half_extents: [12.25, 0.25]}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [13.64, 5.8], goal: [-1.52, 6.05], time: 53.33, heading: -3.109, replaces: 2, speed: 1.2}
  - {start: [12.51, 6.19], goal: [-0.63, 3.08], time: 70, heading: -2.978, replaces: 11, speed: 1.2}
  - {start: [13.2, 6.51], goal: [0.33, 6.47], time: 71.33, heading: 2.503, replaces: 14, speed: 1.2}
  - {start: [12.61, 6.38], goal: [0.68, 5.71], time: 72.67, heading: 2.773, replaces: 15, speed: 1.13}
  - {start: [12.81, 6.52], goal: [0.95, 7.68], time: 74.67, heading: 2.625, replaces: 20, speed: 1.2}
  - {start: [11.33, 5.2], goal: [3.05, 2.8], time: 76.67, heading: -2.58, replaces: 21, speed: 1.2}
  - {start: [10.17, 4.86], goal: [4.65, 4.2], time: 89.33, heading: -2.839, replaces: 27, speed: 1.2}
  - {start: [3.08, 2.76], goal: [12.22, 4.83], time: 96.67, heading: 0.432, replaces: 30, speed: 1.2}
  - {start: [11.2, 5.57], goal: [2.26, 5.33], time: 99.33, heading: -3.084, replaces: 31, speed: 1.2}
  - {start: [13.06, 5.51], goal: [-0.55, 6.21], time: 120.67, heading: -3.083, replaces: 37, speed: 1.2}
  - {start: [10.9, 4.26], goal: [-1.74, 1.01], time: 128.67, heading: -2.865, replaces: 38, speed: 1.2}
  - {start: [11.13, 5.34], goal: [-0.55, 4.5], time: 131.33, heading: -3.081, replaces: 39, speed: 1.2}
  - {start: [12.92, 6.06], goal: [-2.04, 4.48], time: 142, heading: 3.032, replaces: 44, speed: 1.2}
  - {start: [-4.44, 4.62], goal: [11.29, 5.57], time: 149.33, heading: 0.459, replaces: 48, speed: 1.2}
  - {start: [1.25, 7.97], goal: [11.69, 6.38], time: 190.67, heading: -0.426, replaces: 57, speed: 1.2}
  - {start: [7.5, 7.25], goal: [0.12, 9.62], time: 190.67, heading: 2.868, replaces: 50, speed: 1.2}
  - {start: [12.65, 5.17], goal: [-1.24, 1.33], time: 206.67, heading: -2.657, replaces: 61, speed: 1.2}
  - {start: [10.56, 6.37], goal: [2.7, 4.08], time: 211.33, heading: -2.984, replaces: 63, speed: 1.2}
  - {start: [-2.14, 0.04], goal: [11.27, 5.12], time: 243.33, heading: 0.64, replaces: 68, speed: 1.2}
  - {start: [6.93, 4.35], goal: [-1.03, 2.18], time: 243.33, heading: -2.814, replaces: 64, speed: 1.2}
  - {start: [9.85, 4.8], goal: [-1.19, 2.66], time: 277.33, heading: -2.83, replaces: 69, speed: 1.2}
  - {start: [-2.66, 4.51], goal: [11.04, 5.84], time: 280, heading: -0.029, replaces: 70, speed: 1.2}
  - {start: [12.7, 5.68], goal: [-0.84, 1.71], time: 281.33, heading: -2.934, replaces: 75, speed: 1.2}
  - {start: [11.99, 5.08], goal: [-3.89, -0.7], time: 314.67, heading: -2.828, replaces: 87, speed: 1.2}
  - {start: [3.7, 5.02], goal: [-1.77, 1.6], time: 340.67, heading: -2.688, replaces: 104, speed: 1.2}
  - {start: [-3.07, 4.58], goal: [13.01, 5.22], time: 340.67, heading: 0.148, replaces: 109, speed: 1.2}
  - {start: [12.2, 4.99], goal: [-1.09, 0.73], time: 360.67, heading: -2.85, replaces: 114, speed: 1.1}
  - {start: [-0.55, 1.19], goal: [12.59, 4.98], time: 362.67, heading: 0.512, replaces: 116, speed: 1.2}
  - {start: [-2.57, 0.9], goal: [13.25, 4.97], time: 364.67, heading: 0.873, replaces: 117, speed: 1.2}
  - {start: [10.73, 5.96], goal: [-1.6, 9.7], time: 415.33, heading: 2.889, replaces: 121, speed: 1.2}
  - {start: [9.9, 6.58], goal: [-2.33, 3.58], time: 422.67, heading: 3.098, replaces: 124, speed: 1.2}
  - {start: [-5.45, 7.31], goal: [12.02, 6.08], time: 428, heading: 0.123, replaces: 127, speed: 1.2}
  - {start: [10.84, 4.88], goal: [-4.1, 0.5], time: 453.33, heading: -2.958, replaces: 131, speed: 1.2}
  - {start: [12.27, 5.34], goal: [-3.14, 2.56], time: 454.67, heading: -2.962, replaces: 133, speed: 1.2}
  - {start: [-3.17, -1.27], goal: [12.04, 5.07], time: 455.33, heading: 0.912, replaces: 135, speed: 1.2}
  - {start: [12.44, 5.99], goal: [-3.33, 12.05], time: 456, heading: 2.752, replaces: 136, speed: 1.2}
  - {start: [11.95, 5.6], goal: [-2.86, 7.01], time: 459.33, heading: -3.095, replaces: 138, speed: 1.2}
  - {start: [-3.83, -2.44], goal: [12.51, 4.87], time: 461.33, heading: 1.136, replaces: 140, speed: 1.2}
  - {start: [-5.15, 4.12], goal: [12.37, 5.33], time: 465.33, heading: 0.033, replaces: 142, speed: 1.2}
  - {start: [-4.93, 5.21], goal: [11.72, 4.44], time: 465.33, heading: 0.031, replaces: 143, speed: 1.2}
  - {start: [-1.88, 4.28], goal: [12.44, 5.54], time: 486.67, heading: 0.05, replaces: 146, speed: 1.2}
  - {start: [-1.58, 3.42], goal: [12.97, 4.67], time: 486.67, heading: 0.069, replaces: 145, speed: 1.2}
  - {start: [-2.36, 1.16], goal: [12.25, 4.76], time: 491.33, heading: 0.823, replaces: 148, speed: 1.2}
  - {start: [-3.01, 4.24], goal: [13.37, 4.87], time: 497.33, heading: 0.034, replaces: 153, speed: 1.2}
  - {start: [0.12, 1.45], goal: [12.6, 4.93], time: 508.67, heading: 0.492, replaces: 157, speed: 1.2}
  - {start: [-1.09, 5.33], goal: [12.53, 5.69], time: 516.67, heading: 0.02, replaces: 159, speed: 1.2}
  - {start: [11.65, 5.63], goal: [-4.63, 3.06], time: 518, heading: -2.852, replaces: 160, speed: 1.2}
  - {start: [-2.88, 4.74], goal: [13.26, 5.64], time: 521.33, heading: -0.252, replaces: 164, speed: 1.2}
  - {start: [12.54, 4.31], goal: [1.77, 1.98], time: 524.67, heading: -2.642, replaces: 167, speed: 1.2}
  - {start: [-2.42, 4.99], goal: [13.25, 5.68], time: 541.33, heading: 0.134, replaces: 169, speed: 1.2}
  - {start: [-1.9, 0.09], goal: [13.91, 5.62], time: 543.33, heading: 0.78, replaces: 172, speed: 1.2}
  - {start: [-3.14, 13.21], goal: [13.11, 5.66], time: 552.67, heading: -1.128, replaces: 174, speed: 1.2}
  - {start: [-1.98, 0.1], goal: [14.15, 5.64], time: 552.67, heading: 0.688, replaces: 175, speed: 1.2}
  - {start: [-1.79, 5.43], goal: [13, 5.78], time: 558, heading: 0.028, replaces: 178, speed: 1.2}
  - {start: [-1.54, 4.23], goal: [13.55, 5.28], time: 558, heading: -0.01, replaces: 179, speed: 1.2}
  - {start: [-0.79, 4.28], goal: [13.37, 4.96], time: 560, heading: -0.039, replaces: 180, speed: 1.2}
  - {start: [-2.98, 8.82], goal: [11.79, 5.96], time: 564, heading: -0.173, replaces: 187, speed: 1.2}
  - {start: [-3.14, 7.07], goal: [12.3, 4.95], time: 564, heading: 0.124, replaces: 186, speed: 1.2}
  - {start: [-2.8, 9.5], goal: [12.22, 6.55], time: 564, heading: -0.165, replaces: 188, speed: 1.2}
  - {start: [12.71, 4.95], goal: [-4.6, -1.81], time: 592.67, heading: -2.757, replaces: 195, speed: 1.2}
  - {start: [12.76, 6.28], goal: [-2.62, 11.08], time: 595.33, heading: 2.889, replaces: 198, speed: 1.2}
  - {start: [13.26, 5.37], goal: [-2.34, 0.54], time: 596, heading: -2.515, replaces: 200, speed: 1.2}
  - {start: [12.01, 6.94], goal: [-5.84, 6.95], time: 597.33, heading: 2.767, replaces: 201, speed: 1.2}
  - {start: [13.32, 5.77], goal: [-4.26, 7.54], time: 614, heading: 2.929, replaces: 214, speed: 1.2}
  - {start: [12.45, 4.75], goal: [-3.16, 0.42], time: 626.67, heading: -2.825, replaces: 220, speed: 1.2}
  - {start: [-2.45, 0.24], goal: [13.5, 5.21], time: 628, heading: 0.905, replaces: 221, speed: 1.2}
  - {start: [-3.28, -2], goal: [13.03, 5], time: 633.33, heading: 1.09, replaces: 222, speed: 1.2}
  - {start: [-0.71, 5.6], goal: [12.72, 5.52], time: 635.33, heading: 0.028, replaces: 223, speed: 1.2}
  - {start: [12.81, 6.56], goal: [-0.83, 7.11], time: 641.33, heading: 2.871, replaces: 226, speed: 1.2}
  - {start: [-3.38, 4.31], goal: [13.53, 5], time: 645.33, heading: -0.067, replaces: 231, speed: 1.2}
  - {start: [-3.11, 5.32], goal: [13.18, 5.24], time: 645.33, heading: -0.107, replaces: 230, speed: 1.2}
  - {start: [12.83, 5.79], goal: [0.15, 3.78], time: 658, heading: -3.087, replaces: 236, speed: 1.2}
  - {start: [-1.38, 8.19], goal: [13.98, 5.64], time: 661.33, heading: -0.069, replaces: 241, speed: 1.2}
  - {start: [-1.57, 5.57], goal: [13.43, 5.4], time: 661.33, heading: -0.048, replaces: 239, speed: 1.2}
  - {start: [-1.36, 4.73], goal: [13.46, 5.1], time: 661.33, heading: 0.034, replaces: 240, speed: 1.2}
  - {start: [-2.56, 5.74], goal: [12.82, 6.72], time: 662, heading: 0.468, replaces: 243, speed: 1.2}
  - {start: [4.12, 6.31], goal: [13.23, 6.08], time: 673.33, heading: 0, replaces: 245, speed: 1.2}
  - {start: [2.31, 4.06], goal: [13.41, 5.12], time: 673.33, heading: -0.163, replaces: 247, speed: 1.2}
  - {start: [12.87, 7.34], goal: [-1.88, 3.17], time: 680, heading: 2.698, replaces: 250, speed: 1.2}
  - {start: [0.54, 5.08], goal: [13.45, 5.7], time: 681.33, heading: 0.086, replaces: 254, speed: 1.2}
  - {start: [-2.16, 5.98], goal: [12.82, 6.46], time: 686.67, heading: 0, replaces: 264, speed: 1.2}
  - {start: [-0.92, 1.99], goal: [13.32, 4.79], time: 686.67, heading: 0.16, replaces: 270, speed: 1.2}
  - {start: [-1.38, 3.89], goal: [13.41, 6.07], time: 686.67, heading: 0.184, replaces: 268, speed: 0.9}
  - {start: [12.96, 6.32], goal: [3.28, 6.6], time: 692, heading: -2.861, replaces: 279, speed: 1.14}
  - {start: [-3.05, 5.29], goal: [11.59, 7], time: 692, heading: 0.316, replaces: 280, speed: 1.2}
  - {start: [13.07, 6.21], goal: [4.02, 5.24], time: 694.67, heading: -3.042, replaces: 283, speed: 1.2}
  - {start: [-3.93, 5.63], goal: [5.43, 7.08], time: 696, heading: 0.179, replaces: 285, speed: 1.2}
  - {start: [5.15, 7.64], goal: [13.28, 5.88], time: 711.33, heading: -0.271, replaces: 301, speed: 1.2}
  - {start: [2.96, 7.39], goal: [12.98, 5.86], time: 711.33, heading: -0.034, replaces: 302, speed: 1.2}
  - {start: [2.74, 2.62], goal: [-2.32, -0.3], time: 711.33, heading: -2.622, replaces: 293, speed: 1.2}
  - {start: [7.87, 4.33], goal: [12.91, 5.29], time: 711.33, heading: 0.213, replaces: 299, speed: 1.14}
  - {start: [0.34, 6.96], goal: [13.5, 5.36], time: 720.67, heading: -0.093, replaces: 312, speed: 1.2}
  - {start: [-1.71, 10.7], goal: [12.74, 5.62], time: 722.67, heading: -0.539, replaces: 315, speed: 1.2}
  - {start: [-1.87, 6.4], goal: [12.92, 5.65], time: 723.33, heading: -0.055, replaces: 316, speed: 0.81}
  - {start: [6.99, 5.34], goal: [-0.11, 4.8], time: 747.33, heading: -3.058, replaces: 318, speed: 1.2}
  - {start: [11.16, 4.54], goal: [-2.25, 1.87], time: 749.33, heading: -3.075, replaces: 321, speed: 1.2}
  - {start: [-4.43, 4.56], goal: [13.4, 6.59], time: 754, heading: 0.384, replaces: 331, speed: 1.2}
  - {start: [13.33, 5.77], goal: [-0.62, 2.09], time: 758, heading: -3.082, replaces: 332, speed: 1.2}
  - {start: [-4.14, 5.88], goal: [11.03, 5.57], time: 759.33, heading: -0.011, replaces: 336, speed: 1.2}
  - {start: [-3.49, 7.54], goal: [12.41, 6.54], time: 759.33, heading: -0.225, replaces: 338, speed: 1.2}
delta: 0.05
predictor: {name: cv, model_set: eth}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: eth/test/biwi_eth.txt
