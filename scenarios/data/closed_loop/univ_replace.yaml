# univ_replace: closed-loop episode set generated from univ.yaml by
#   covnav scenarios generate univ.yaml --protocol replace --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 434 pedestrians 227 qualify; left out: 68 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 24 with an end in or beside a static obstacle or not connected, 87 with another pedestrian within 0.7 m of the start, 28 whose time limit (3.0 x length / v_max) ends after the recording. The evaluation set: the first 100 in the seeded order.
# Static obstacles: the 344 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 2 never-entered patches of fewer than 4 cells were left free. Predicted with the split-univ models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: univ_replace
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
  - {start: [7.3, 3.25], goal: [0.3, 5.17], time: 0, heading: 2.874, replaces: 219, speed: 0}
  - {start: [8.21, 4.15], goal: [0.3, 5.73], time: 0, heading: 2.944, replaces: 220, speed: 0}
  - {start: [14.35, 7.85], goal: [12.04, 13.67], time: 0, heading: 1.864, replaces: 9, speed: 0.59}
  - {start: [0.35, 2.98], goal: [14.44, 1.58], time: 1.6, heading: 0.266, replaces: 24, speed: 1.2}
  - {start: [0.31, 7.85], goal: [14.77, 8.67], time: 7.6, heading: 0.049, replaces: 78, speed: 0.66}
  - {start: [15.12, 4.55], goal: [11.37, 13.65], time: 8.8, heading: 1.871, replaces: 31, speed: 1.2}
  - {start: [11.52, 1.7], goal: [15, 7.04], time: 9.6, heading: 0.451, replaces: 419, speed: 0.12}
  - {start: [11.05, 2.71], goal: [14.84, 8.06], time: 9.6, heading: 0.404, replaces: 420, speed: 0.34}
  - {start: [2.02, 13.42], goal: [15.1, 4.73], time: 12, heading: -0.799, replaces: 79, speed: 0.97}
  - {start: [12.28, 13.7], goal: [14.96, 5.86], time: 13.2, heading: -1.649, replaces: 82, speed: 0.46}
  - {start: [0.41, 5.67], goal: [14.77, 11.19], time: 13.2, heading: 0.263, replaces: 80, speed: 0.89}
  - {start: [0.4, 4.98], goal: [15.23, 8.91], time: 13.6, heading: 0.107, replaces: 81, speed: 0.94}
  - {start: [8.65, 2.56], goal: [14.83, 8.64], time: 18.4, heading: 2.437, replaces: 411, speed: 0.26}
  - {start: [12.18, 12.48], goal: [14.77, 7.11], time: 19.6, heading: -1.776, replaces: 84, speed: 0.25}
  - {start: [9.43, 11.37], goal: [15.08, 3.5], time: 20, heading: -1.717, replaces: 316, speed: 0.4}
  - {start: [0.71, 3.28], goal: [15.27, 6.89], time: 22, heading: 0.209, replaces: 86, speed: 0.78}
  - {start: [14.84, 5.47], goal: [0.25, 8.03], time: 23.6, heading: 2.677, replaces: 39, speed: 0.61}
  - {start: [0.24, 8.28], goal: [14.95, 4.92], time: 25.2, heading: -0.103, replaces: 221, speed: 0.43}
  - {start: [0.42, 3.45], goal: [14.96, 7.44], time: 25.6, heading: 0.183, replaces: 233, speed: 0.85}
  - {start: [14.48, 1], goal: [2.06, 13.51], time: 27.6, heading: 2.899, replaces: 42, speed: 1.2}
  - {start: [0.47, 6.94], goal: [12.33, 13.47], time: 28.8, heading: 0.247, replaces: 87, speed: 0.79}
  - {start: [10.46, 12.85], goal: [14.94, 6.06], time: 28.8, heading: -1.177, replaces: 223, speed: 0.42}
  - {start: [15.2, 8.33], goal: [12.53, 13.29], time: 30.8, heading: 2.054, replaces: 275, speed: 1.13}
  - {start: [14.97, 3.03], goal: [0.25, 4.51], time: 32, heading: 3.12, replaces: 48, speed: 1.09}
  - {start: [10.49, 12.44], goal: [9.23, -0.14], time: 35.2, heading: -2.281, replaces: 227, speed: 1.04}
  - {start: [0.34, 6.16], goal: [15.02, 5.31], time: 35.2, heading: -0.319, replaces: 91, speed: 0.76}
  - {start: [11.14, 12.63], goal: [8.53, -0.02], time: 35.6, heading: -2.625, replaces: 228, speed: 0.47}
  - {start: [14.97, 9.51], goal: [15.13, 1.5], time: 36, heading: -3.068, replaces: 50, speed: 1.07}
  - {start: [0.39, 5.86], goal: [11.27, 13.62], time: 38, heading: 0.156, replaces: 93, speed: 0.99}
  - {start: [14.66, 10.2], goal: [12.06, 13.56], time: 42.8, heading: 2.313, replaces: 310, speed: 0.88}
  - {start: [14.88, 5.2], goal: [0.32, 7.01], time: 43.2, heading: 2.754, replaces: 53, speed: 1.2}
  - {start: [11.3, 12.53], goal: [0.3, 7.74], time: 46, heading: -2.063, replaces: 231, speed: 0.9}
  - {start: [14.85, 7.8], goal: [0.24, 7.06], time: 48.4, heading: -2.901, replaces: 57, speed: 0.84}
  - {start: [0.46, 5.62], goal: [15.01, 1.18], time: 52, heading: -0.431, replaces: 100, speed: 0.67}
  - {start: [0.39, 4.42], goal: [15.01, 0.58], time: 57.6, heading: 0, replaces: 102, speed: 0.88}
  - {start: [0.05, 7.05], goal: [1.99, 13.48], time: 58.4, heading: -0.952, replaces: 72, speed: 1}
  - {start: [8.12, 1.53], goal: [0.42, 3.41], time: 59.6, heading: 2.712, replaces: 413, speed: 0.85}
  - {start: [9.5, 11.89], goal: [15.15, 7.86], time: 61.2, heading: -0.969, replaces: 347, speed: 0.59}
  - {start: [0.42, 4.58], goal: [15.08, 6.52], time: 62.4, heading: -0.098, replaces: 103, speed: 0.55}
  - {start: [10.26, 12.54], goal: [15.02, 12.51], time: 63.2, heading: 0.114, replaces: 348, speed: 0.59}
  - {start: [10.19, 12.77], goal: [14.84, 12.7], time: 64.4, heading: 0.075, replaces: 349, speed: 1.09}
  - {start: [11.46, 6.06], goal: [0.42, 5.8], time: 66.8, heading: -3.072, replaces: 423, speed: 0.25}
  - {start: [14.99, 4.87], goal: [12.26, 13.49], time: 67.2, heading: 1.943, replaces: 68, speed: 1.2}
  - {start: [14.99, 9.48], goal: [0.14, 8.12], time: 67.6, heading: -2.969, replaces: 236, speed: 0.99}
  - {start: [12.1, 5.64], goal: [0.34, 6.59], time: 69.2, heading: -2.803, replaces: 426, speed: 0.7}
  - {start: [11.82, 4.02], goal: [15.13, 0.61], time: 69.2, heading: -0.8, replaces: 424, speed: 0}
  - {start: [15.06, 1.19], goal: [15.03, 7.16], time: 70.4, heading: 2.776, replaces: 238, speed: 1.2}
  - {start: [1.92, 13.58], goal: [6.31, 10.95], time: 72.8, heading: -0.722, replaces: 241, speed: 0.76}
  - {start: [0.08, 7.71], goal: [14.31, 11.74], time: 74, heading: -0.021, replaces: 110, speed: 0.76}
  - {start: [13.22, 13.36], goal: [15.01, 9.68], time: 75.6, heading: -1.134, replaces: 351, speed: 0.62}
  - {start: [10.97, 13.44], goal: [14.89, 8.62], time: 76.4, heading: -1.146, replaces: 352, speed: 0.65}
  - {start: [0.35, 4.11], goal: [15.02, 4.15], time: 76.4, heading: -0.285, replaces: 242, speed: 0.71}
  - {start: [11.78, 13.41], goal: [15.04, 9.25], time: 78.4, heading: -0.983, replaces: 353, speed: 0.82}
  - {start: [14.91, 9.07], goal: [0.25, 8.33], time: 78.8, heading: 2.987, replaces: 113, speed: 1.2}
  - {start: [11.2, 12.48], goal: [0.16, 3.98], time: 80.4, heading: -2.466, replaces: 321, speed: 0.35}
  - {start: [14.73, 4.94], goal: [0.13, 4.44], time: 81.2, heading: 3.027, replaces: 117, speed: 1.2}
  - {start: [9.33, 12.62], goal: [0.24, 8.35], time: 87.6, heading: -0.737, replaces: 322, speed: 0.63}
  - {start: [14.96, 6.86], goal: [0.03, 6.46], time: 87.6, heading: -2.816, replaces: 121, speed: 1.2}
  - {start: [14.77, 5.25], goal: [0.35, 13.46], time: 88.4, heading: -3.073, replaces: 122, speed: 1.2}
  - {start: [14.67, 6.33], goal: [1.6, 13.54], time: 91.2, heading: 3.009, replaces: 127, speed: 1.06}
  - {start: [0.35, 4.07], goal: [15.1, 4.73], time: 91.6, heading: 0.249, replaces: 248, speed: 0.85}
  - {start: [14.54, 5.55], goal: [0.17, 13.6], time: 91.6, heading: 3.085, replaces: 128, speed: 1.09}
  - {start: [14.84, 9.93], goal: [11.47, 13.4], time: 92.4, heading: 2.544, replaces: 380, speed: 1.06}
  - {start: [0.34, 12.96], goal: [14.85, 6.43], time: 92.8, heading: -0.394, replaces: 324, speed: 0.17}
  - {start: [14.99, 6.9], goal: [14.63, 0.82], time: 94, heading: -1.679, replaces: 384, speed: 1.17}
  - {start: [0.83, 13.59], goal: [14.93, 6.72], time: 94.4, heading: -0.424, replaces: 325, speed: 0.41}
  - {start: [0.26, 6.13], goal: [14.86, 11.11], time: 100.4, heading: 0.691, replaces: 254, speed: 1.01}
  - {start: [14.88, 6.71], goal: [0.26, 7.02], time: 100.8, heading: 3.028, replaces: 140, speed: 1.02}
  - {start: [6.67, 10.43], goal: [0.75, 13.6], time: 102.8, heading: -2.24, replaces: 326, speed: 0.49}
  - {start: [0.45, 7.68], goal: [12.26, 13.76], time: 106, heading: -0.226, replaces: 142, speed: 1.11}
  - {start: [0.46, 8.23], goal: [8.29, 5.56], time: 106.8, heading: -0.848, replaces: 256, speed: 0.39}
  - {start: [14.91, 8.69], goal: [0.43, 5.51], time: 109.2, heading: 3.142, replaces: 277, speed: 1.2}
  - {start: [14.91, 0.95], goal: [0.37, 4.26], time: 113.2, heading: 3.128, replaces: 146, speed: 1.2}
  - {start: [14.76, 4.93], goal: [0.31, 6.84], time: 122.4, heading: 2.94, replaces: 151, speed: 1.17}
  - {start: [6.71, 10.82], goal: [0.3, 8.18], time: 124, heading: -1.921, replaces: 329, speed: 0.5}
  - {start: [15.03, 9.52], goal: [10.76, 13.19], time: 130.8, heading: 2.566, replaces: 395, speed: 0.82}
  - {start: [0.3, 6], goal: [9.34, 11.74], time: 131.2, heading: 0.16, replaces: 159, speed: 0.6}
  - {start: [14.9, 10.63], goal: [0.55, 6.73], time: 132, heading: -2.389, replaces: 396, speed: 0.75}
  - {start: [14.71, 10], goal: [11.29, 13.49], time: 135.6, heading: 2.829, replaces: 160, speed: 0.86}
  - {start: [0.39, 8.16], goal: [7.39, 10.81], time: 137.2, heading: -0.024, replaces: 162, speed: 0.78}
  - {start: [0.3, 6.31], goal: [14.97, 6.35], time: 140.8, heading: -0.161, replaces: 262, speed: 1}
  - {start: [9.36, 12.33], goal: [0.32, 7.91], time: 144.8, heading: -0.516, replaces: 335, speed: 0.12}
  - {start: [14.75, 8.14], goal: [10.57, 7.71], time: 145.2, heading: -2.849, replaces: 278, speed: 0.25}
  - {start: [14.33, 12.41], goal: [0.45, 6.66], time: 147.6, heading: -2.145, replaces: 360, speed: 0.76}
  - {start: [14.76, 7.58], goal: [12.62, 13.67], time: 151.2, heading: 2.395, replaces: 283, speed: 0.83}
  - {start: [14.74, 7.73], goal: [0.38, 6.93], time: 154, heading: 2.704, replaces: 286, speed: 0.31}
  - {start: [14.87, 6.91], goal: [11.87, 13.71], time: 158, heading: 1.965, replaces: 175, speed: 1.2}
  - {start: [14.36, 12.49], goal: [0.15, 7.58], time: 158.4, heading: -1.366, replaces: 364, speed: 0.37}
  - {start: [14.76, 6.07], goal: [1.67, 13.44], time: 159.6, heading: -3.004, replaces: 176, speed: 1.18}
  - {start: [0.22, 3.99], goal: [15.2, 10.39], time: 160.8, heading: 0.432, replaces: 178, speed: 0.98}
  - {start: [14.56, 7.42], goal: [0.3, 7.53], time: 162.4, heading: 2.935, replaces: 179, speed: 1.1}
  - {start: [14.68, 7.51], goal: [10.38, 12.71], time: 163.6, heading: 2.06, replaces: 180, speed: 0.79}
  - {start: [0.51, 3.83], goal: [14.75, 2.69], time: 169.2, heading: 0.201, replaces: 184, speed: 0.77}
  - {start: [8.33, 5.56], goal: [14.99, 3.1], time: 172, heading: -0.884, replaces: 417, speed: 0.45}
  - {start: [7.69, 5.14], goal: [15.09, 0.4], time: 172, heading: -0.385, replaces: 418, speed: 0.26}
  - {start: [0.42, 5.08], goal: [14.67, 5.65], time: 176.8, heading: 0.193, replaces: 189, speed: 0.69}
  - {start: [0.36, 4.03], goal: [14.74, 5.01], time: 177.2, heading: 0.146, replaces: 190, speed: 0.53}
  - {start: [14.83, 10.07], goal: [10.2, 12.63], time: 180.4, heading: 2.54, replaces: 400, speed: 1.05}
  - {start: [14.99, 10.08], goal: [9.84, 12.64], time: 183.2, heading: 2.881, replaces: 401, speed: 0.84}
  - {start: [14.95, 10.5], goal: [9.42, 12.43], time: 184.4, heading: 2.934, replaces: 402, speed: 0.63}
delta: 0.05
predictor: {name: cv, model_set: univ}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: univ/test/students003.txt
