# eth_replace: closed-loop episode set generated from eth.yaml by
#   covnav scenarios generate eth.yaml --protocol replace --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 360 pedestrians 263 qualify; left out: 36 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 14 with an end in or beside a static obstacle or not connected, 27 with another pedestrian within 0.7 m of the start, 20 whose time limit (3.0 x length / v_max) ends after the recording. The evaluation set: the first 100 in the seeded order.
# Static obstacles: the 1049 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-eth models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: eth_replace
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
  - {start: [11.84, 5.82], goal: [-0.75, 5.65], time: 56.67, heading: 3.034, replaces: 6, speed: 1.2}
  - {start: [12.09, 6.95], goal: [-1.48, 3.9], time: 70, heading: -3.113, replaces: 12, speed: 1.04}
  - {start: [13.05, 6.62], goal: [-0.36, 6.97], time: 73.33, heading: 2.691, replaces: 17, speed: 1.2}
  - {start: [12.81, 6.25], goal: [1.26, 6.73], time: 74, heading: 2.992, replaces: 18, speed: 1.11}
  - {start: [11.07, 4.94], goal: [1.35, 4.33], time: 85.33, heading: -2.973, replaces: 24, speed: 1.2}
  - {start: [10.02, 4.29], goal: [-1.79, 3.53], time: 96.67, heading: -2.976, replaces: 28, speed: 1.2}
  - {start: [13.1, 6.2], goal: [0.19, 9.45], time: 102, heading: 2.882, replaces: 33, speed: 1.2}
  - {start: [3.03, 2.72], goal: [11.88, 4.87], time: 116.67, heading: 0.387, replaces: 35, speed: 1.2}
  - {start: [-2.42, -0.46], goal: [12.78, 4.47], time: 132, heading: 0.971, replaces: 40, speed: 1.2}
  - {start: [12.61, 5.88], goal: [-3.12, 3.39], time: 140.67, heading: 2.862, replaces: 41, speed: 1.2}
  - {start: [11.93, 5.31], goal: [2.49, 3.74], time: 146.67, heading: -3.008, replaces: 46, speed: 1.2}
  - {start: [11.67, 6.02], goal: [4.26, 6.41], time: 151.33, heading: -3.096, replaces: 49, speed: 1.2}
  - {start: [12.56, 5.46], goal: [-0.46, 5.54], time: 194, heading: -2.904, replaces: 58, speed: 1.2}
  - {start: [13.26, 6.28], goal: [-1.82, 2.14], time: 206.67, heading: 3.024, replaces: 62, speed: 1.2}
  - {start: [-2.46, 6.05], goal: [12.52, 5.51], time: 280, heading: -0.037, replaces: 72, speed: 1.2}
  - {start: [-2.31, 5.3], goal: [10.91, 6.06], time: 280, heading: 0, replaces: 71, speed: 1.2}
  - {start: [12.45, 4.92], goal: [-0.96, 0.92], time: 281.33, heading: -2.986, replaces: 74, speed: 1.06}
  - {start: [12.07, 4.37], goal: [-3.16, 2.63], time: 287.33, heading: -2.962, replaces: 77, speed: 1.2}
  - {start: [-2.19, 5], goal: [12, 5.64], time: 287.33, heading: 0.171, replaces: 78, speed: 1.2}
  - {start: [-2.27, 5.91], goal: [11.69, 5.87], time: 290.67, heading: 0.171, replaces: 80, speed: 1.2}
  - {start: [-3.79, 6.99], goal: [11.99, 5.62], time: 297.33, heading: 0.043, replaces: 82, speed: 1.05}
  - {start: [12.34, 4.79], goal: [-4.16, -3.17], time: 313.33, heading: -2.853, replaces: 86, speed: 1.2}
  - {start: [0.43, 9.54], goal: [12.31, 5.85], time: 315.33, heading: -0.413, replaces: 90, speed: 1.2}
  - {start: [-1.99, 5.65], goal: [12.14, 4.83], time: 315.33, heading: 0.07, replaces: 88, speed: 1.2}
  - {start: [12.18, 5.35], goal: [-0.7, 1.82], time: 316.67, heading: -2.892, replaces: 91, speed: 1.2}
  - {start: [-2.79, 5.55], goal: [7.99, 5.75], time: 326, heading: -0.071, replaces: 96, speed: 1.2}
  - {start: [12.76, 6.78], goal: [5.3, 6.53], time: 326.67, heading: 2.909, replaces: 97, speed: 1.17}
  - {start: [3.54, 6.15], goal: [-2.14, 2.15], time: 340.67, heading: -2.573, replaces: 105, speed: 1.2}
  - {start: [-3, 5.3], goal: [12.95, 5.87], time: 340.67, heading: 0.149, replaces: 110, speed: 1.2}
  - {start: [-2.12, -0.54], goal: [11.61, 4.17], time: 343.33, heading: 0.855, replaces: 111, speed: 1.2}
  - {start: [12.64, 5.35], goal: [-0.56, 4.49], time: 348, heading: -2.934, replaces: 112, speed: 1.2}
  - {start: [-2.63, -0.35], goal: [10.71, 5.27], time: 366, heading: 0.751, replaces: 118, speed: 1.2}
  - {start: [12.96, 6.37], goal: [5.76, 8.12], time: 370, heading: 2.789, replaces: 119, speed: 1.2}
  - {start: [-5.19, 6.38], goal: [11.57, 4.74], time: 428, heading: 0.134, replaces: 126, speed: 1.2}
  - {start: [-1.72, 4.83], goal: [13.11, 4.93], time: 432, heading: -0.178, replaces: 128, speed: 1.2}
  - {start: [10.45, 3.88], goal: [-3.41, -0.17], time: 453.33, heading: -3.006, replaces: 130, speed: 1.2}
  - {start: [11.98, 5.84], goal: [-4.13, 6.77], time: 454, heading: 3.038, replaces: 132, speed: 1.2}
  - {start: [-2.27, 11.61], goal: [13.11, 5.88], time: 455.33, heading: -0.736, replaces: 134, speed: 1.2}
  - {start: [12.58, 4.94], goal: [-3.64, 5.62], time: 459.33, heading: -3.033, replaces: 139, speed: 1.2}
  - {start: [-3.31, 7.24], goal: [12.05, 5.49], time: 487.33, heading: -0.147, replaces: 147, speed: 1.2}
  - {start: [-4.42, 5.4], goal: [12.48, 5.79], time: 494.67, heading: 0.049, replaces: 152, speed: 1.2}
  - {start: [-4.31, 6.75], goal: [12.86, 5.39], time: 497.33, heading: -0.106, replaces: 155, speed: 1.2}
  - {start: [-2.56, 0.25], goal: [13.47, 5.74], time: 518.67, heading: 0.623, replaces: 161, speed: 1.2}
  - {start: [12.88, 5.97], goal: [-4.76, 6.88], time: 518.67, heading: 3.047, replaces: 162, speed: 1.2}
  - {start: [12.29, 5.16], goal: [-2.63, -0.2], time: 520.67, heading: -2.858, replaces: 163, speed: 1.2}
  - {start: [-1.77, 0.26], goal: [12.6, 5.06], time: 524, heading: 0.614, replaces: 166, speed: 1.2}
  - {start: [-2.04, 0.21], goal: [13.68, 5.47], time: 541.33, heading: 0.6, replaces: 170, speed: 1.2}
  - {start: [12.82, 5.69], goal: [-3.57, 6.9], time: 558, heading: 2.901, replaces: 176, speed: 1.2}
  - {start: [-1.11, 4.92], goal: [13.47, 5.74], time: 560, heading: -0.117, replaces: 181, speed: 1.2}
  - {start: [-1.98, 6.4], goal: [13.06, 5.59], time: 564, heading: -0.304, replaces: 185, speed: 1.2}
  - {start: [11.99, 7.34], goal: [-4.58, -1.35], time: 565.33, heading: 2.796, replaces: 189, speed: 1.2}
  - {start: [1.19, 1.87], goal: [13.31, 5.34], time: 567.33, heading: 0.344, replaces: 191, speed: 1.2}
  - {start: [13.43, 5.21], goal: [-3.59, -0.24], time: 593.33, heading: -3.012, replaces: 196, speed: 1.16}
  - {start: [12.43, 6.04], goal: [-4.47, 0.28], time: 594, heading: -3.131, replaces: 197, speed: 1.2}
  - {start: [-1.31, 4.48], goal: [11.92, 5.64], time: 596, heading: 0.093, replaces: 199, speed: 1.2}
  - {start: [13.12, 4.75], goal: [-1.09, 0.97], time: 599.33, heading: -2.795, replaces: 205, speed: 1.2}
  - {start: [-2.81, 5.16], goal: [13.6, 4.99], time: 603.33, heading: -0.058, replaces: 207, speed: 1.2}
  - {start: [-3.41, -1.97], goal: [13.32, 5.31], time: 606, heading: 0.901, replaces: 209, speed: 1.2}
  - {start: [-3.15, 5.55], goal: [12.79, 5.58], time: 607.33, heading: -0.009, replaces: 210, speed: 1.2}
  - {start: [-3.28, 4.75], goal: [13.68, 5.26], time: 607.33, heading: -0.01, replaces: 211, speed: 1.2}
  - {start: [12.68, 6.64], goal: [-3.61, 7.14], time: 613.33, heading: 2.803, replaces: 212, speed: 1.2}
  - {start: [-6.57, 4.94], goal: [12.67, 5.2], time: 620, heading: -0.171, replaces: 218, speed: 1.2}
  - {start: [10.78, 6.43], goal: [-2.22, -0.28], time: 620, heading: -2.993, replaces: 215, speed: 1.2}
  - {start: [-6.49, 5.93], goal: [12.52, 6.05], time: 620, heading: -0.165, replaces: 217, speed: 1.2}
  - {start: [-2.37, 4.43], goal: [13.57, 4.79], time: 626.67, heading: -0.059, replaces: 219, speed: 1.2}
  - {start: [-1.46, 6.86], goal: [11.38, 5.91], time: 635.33, heading: -0.09, replaces: 224, speed: 1.2}
  - {start: [0.08, 9.05], goal: [12.99, 6.22], time: 652, heading: -0.322, replaces: 233, speed: 1.2}
  - {start: [-0.92, 9.05], goal: [13.9, 6.27], time: 661.33, heading: -0.103, replaces: 242, speed: 1.2}
  - {start: [-2.59, 5.75], goal: [13.49, 6.73], time: 664.67, heading: 0.196, replaces: 244, speed: 1.2}
  - {start: [3.96, 5.35], goal: [13.63, 5.39], time: 673.33, heading: 0.131, replaces: 246, speed: 1.2}
  - {start: [2.61, 5.05], goal: [13.54, 5], time: 680, heading: -0.053, replaces: 253, speed: 1.2}
  - {start: [12.51, 7.19], goal: [-0.76, 3.35], time: 681.33, heading: 2.814, replaces: 256, speed: 1.2}
  - {start: [-1.72, 7.41], goal: [13.77, 6.59], time: 683.33, heading: -0.115, replaces: 258, speed: 1.2}
  - {start: [12.7, 7], goal: [-5.76, 4.6], time: 685.33, heading: 3.016, replaces: 261, speed: 1.2}
  - {start: [13.43, 6.56], goal: [-6, 3.41], time: 686, heading: 2.988, replaces: 262, speed: 1.2}
  - {start: [-2.07, 1.9], goal: [12.95, 4.77], time: 686.67, heading: -0.035, replaces: 265, speed: 1.2}
  - {start: [0.1, 3.41], goal: [13.2, 5.03], time: 686.67, heading: -0.012, replaces: 269, speed: 1.2}
  - {start: [-2.43, 4.2], goal: [13.37, 5.38], time: 686.67, heading: 0.197, replaces: 272, speed: 1.2}
  - {start: [13.18, 6.25], goal: [-1.18, 4.74], time: 688, heading: 2.655, replaces: 273, speed: 1.2}
  - {start: [-3.3, 5.59], goal: [11.84, 5.63], time: 690.67, heading: 0.275, replaces: 276, speed: 1.2}
  - {start: [12.51, 6.17], goal: [1.31, 2.46], time: 693.33, heading: -2.842, replaces: 281, speed: 1.07}
  - {start: [4.91, 6.78], goal: [13.4, 5.2], time: 711.33, heading: -0.295, replaces: 300, speed: 1.2}
  - {start: [1.35, 2.72], goal: [13.76, 5.71], time: 711.33, heading: 0.372, replaces: 294, speed: 1.2}
  - {start: [12.9, 6.16], goal: [-1.45, 8.46], time: 712.67, heading: 2.877, replaces: 303, speed: 0.92}
  - {start: [13.38, 5.92], goal: [-1.06, 7.97], time: 713.33, heading: 3.039, replaces: 304, speed: 1.2}
  - {start: [2.2, 8.37], goal: [13.31, 5.69], time: 718, heading: -0.513, replaces: 306, speed: 1.2}
  - {start: [1.47, 6.03], goal: [14.19, 5.22], time: 718.67, heading: -0.278, replaces: 307, speed: 1.2}
  - {start: [1.31, 7.78], goal: [13.05, 5.84], time: 718.67, heading: -0.275, replaces: 310, speed: 1.2}
  - {start: [0.51, 6.68], goal: [12.82, 5.25], time: 718.67, heading: -0.18, replaces: 308, speed: 1.2}
  - {start: [-0.27, 2.74], goal: [13.7, 5.3], time: 720.67, heading: 0.233, replaces: 313, speed: 1.2}
  - {start: [13.14, 5.14], goal: [-1.86, 1.2], time: 749.33, heading: -2.71, replaces: 324, speed: 1.2}
  - {start: [11.11, 5.18], goal: [-3.29, 2.54], time: 749.33, heading: 2.976, replaces: 322, speed: 1.2}
  - {start: [-2.8, 1.84], goal: [13.39, 5.69], time: 752, heading: 0.495, replaces: 327, speed: 1.2}
  - {start: [-2.76, -0.13], goal: [13.89, 5.4], time: 752, heading: 0.742, replaces: 329, speed: 1.2}
  - {start: [-3.58, 0.19], goal: [13.71, 5.9], time: 752, heading: 0.735, replaces: 328, speed: 1.2}
  - {start: [-4.33, 5.52], goal: [12.53, 6.17], time: 752.67, heading: 0.186, replaces: 330, speed: 1.2}
  - {start: [-4.03, 5.21], goal: [12.52, 4.8], time: 759.33, heading: -0.091, replaces: 335, speed: 1.2}
  - {start: [11.96, 5.27], goal: [-0.19, 1.44], time: 759.33, heading: 3.049, replaces: 333, speed: 1.2}
  - {start: [-3.5, 6.64], goal: [12.19, 5.98], time: 759.33, heading: -0.22, replaces: 337, speed: 1.2}
  - {start: [-2.96, 5.37], goal: [11.12, 4.6], time: 759.33, heading: -0.213, replaces: 334, speed: 0.92}
delta: 0.05
predictor: {name: cv, model_set: eth}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: eth/test/biwi_eth.txt
