# zara2_replace: closed-loop episode set generated from zara2.yaml by
#   covnav scenarios generate zara2.yaml --protocol replace --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 204 pedestrians 107 qualify; left out: 6 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 52 with an end in or beside a static obstacle or not connected, 23 with another pedestrian within 0.7 m of the start, 16 whose time limit (3.0 x length / v_max) ends after the recording. The evaluation set: the first 100 in the seeded order.
# Static obstacles: the 554 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 1 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara2 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara2_replace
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
  - {start: [-0.03, 6.83], goal: [15.3, 5.91], time: 8.8, heading: -0.017, replaces: 4, speed: 1.2}
  - {start: [-0, 5.13], goal: [15.13, 5.18], time: 15.2, heading: 0.068, replaces: 8, speed: 1.1}
  - {start: [0.13, 5.64], goal: [15.26, 4.83], time: 17.2, heading: 0.073, replaces: 11, speed: 1.06}
  - {start: [0.15, 4.32], goal: [15.03, 3.63], time: 18, heading: 0.169, replaces: 12, speed: 1.2}
  - {start: [-0.01, 5.2], goal: [15.15, 4.27], time: 18, heading: 0.082, replaces: 13, speed: 1.2}
  - {start: [15.26, 5.22], goal: [0.15, 9.84], time: 22.4, heading: 2.775, replaces: 15, speed: 1.2}
  - {start: [0.31, 5.17], goal: [15.2, 4.75], time: 39.6, heading: 0.066, replaces: 19, speed: 1.2}
  - {start: [13.19, 13.65], goal: [0.1, 7.54], time: 46.4, heading: -1.529, replaces: 20, speed: 0.97}
  - {start: [0.34, 4.13], goal: [15.25, 4.05], time: 46.8, heading: 0.013, replaces: 22, speed: 1.2}
  - {start: [0.06, 5.18], goal: [15.24, 4.46], time: 47.6, heading: 0.206, replaces: 23, speed: 1.17}
  - {start: [0.09, 4.13], goal: [15.43, 4.16], time: 48.8, heading: 0, replaces: 27, speed: 1.2}
  - {start: [15.15, 4.02], goal: [-0.13, 3.75], time: 48.8, heading: -2.936, replaces: 26, speed: 1.2}
  - {start: [0.38, 4.92], goal: [15.22, 4.18], time: 49.2, heading: -0.061, replaces: 28, speed: 1.2}
  - {start: [0.17, 4.52], goal: [15.3, 4.06], time: 54, heading: 0.11, replaces: 31, speed: 1.2}
  - {start: [0.29, 5.59], goal: [15.42, 5.03], time: 56.8, heading: 0.28, replaces: 32, speed: 1.05}
  - {start: [15.12, 4.96], goal: [0.3, 9.55], time: 60.4, heading: 2.508, replaces: 34, speed: 1.2}
  - {start: [15.16, 6.91], goal: [0.11, 6.74], time: 62.4, heading: -3.032, replaces: 36, speed: 1.12}
  - {start: [0.2, 9.87], goal: [-0.14, 3.91], time: 62.4, heading: -1.176, replaces: 38, speed: 0.32}
  - {start: [0.33, 4.61], goal: [13.83, 12.27], time: 72, heading: 0.049, replaces: 41, speed: 1.2}
  - {start: [0.2, 4.82], goal: [15.46, 4.03], time: 77.2, heading: -0.013, replaces: 42, speed: 1.2}
  - {start: [15.23, 4.35], goal: [0.6, -0.19], time: 78.4, heading: -3.121, replaces: 43, speed: 1.2}
  - {start: [15, 5.44], goal: [-0.26, 5.5], time: 82.8, heading: 3.142, replaces: 45, speed: 1.17}
  - {start: [15.26, 5.65], goal: [0.22, 6.42], time: 83.2, heading: 2.989, replaces: 46, speed: 1.2}
  - {start: [14.97, 7.66], goal: [-0.22, 6.12], time: 83.6, heading: -2.525, replaces: 47, speed: 0.74}
  - {start: [14.99, 5.26], goal: [0.13, 6.07], time: 92.8, heading: 3.046, replaces: 51, speed: 1.2}
  - {start: [14.92, 5.67], goal: [-0.28, 6.47], time: 92.8, heading: 3.034, replaces: 50, speed: 1.2}
  - {start: [14.93, 4.06], goal: [0.09, 4.45], time: 93.6, heading: 3.142, replaces: 52, speed: 1.2}
  - {start: [14.98, 5.04], goal: [-0.1, 4.88], time: 95.2, heading: 3.094, replaces: 53, speed: 1.19}
  - {start: [0.01, 5.14], goal: [13.71, 12.45], time: 99.2, heading: -0.05, replaces: 54, speed: 1.16}
  - {start: [0.04, 6.95], goal: [15.25, 5.5], time: 120.8, heading: -0.098, replaces: 58, speed: 0.93}
  - {start: [0.31, 5.98], goal: [15.11, 4.82], time: 121.6, heading: -0.034, replaces: 59, speed: 1.01}
  - {start: [0.06, 7.68], goal: [15.44, 5.27], time: 128.4, heading: -0.293, replaces: 61, speed: 1.17}
  - {start: [0.12, 6.87], goal: [15.43, 4.71], time: 128.4, heading: -0.256, replaces: 60, speed: 1.2}
  - {start: [0.1, 5.37], goal: [15.12, 5.04], time: 132, heading: 0.051, replaces: 64, speed: 1.2}
  - {start: [14.71, 3.9], goal: [0.14, 4.23], time: 142.4, heading: 3.115, replaces: 67, speed: 1.2}
  - {start: [-0.07, 5.24], goal: [15.13, 5.11], time: 150.4, heading: 0.324, replaces: 68, speed: 1.19}
  - {start: [15.21, 5.76], goal: [0.06, 4.73], time: 156.4, heading: 3.022, replaces: 69, speed: 1.2}
  - {start: [14.9, 5.08], goal: [-0.19, 3.83], time: 156.8, heading: 3.06, replaces: 70, speed: 1.2}
  - {start: [-0.18, 6.33], goal: [15.12, 4.41], time: 160, heading: -0.203, replaces: 71, speed: 1.2}
  - {start: [-0.15, 4.71], goal: [15.17, 4.46], time: 163.6, heading: -0.057, replaces: 72, speed: 1.2}
  - {start: [-0.16, 4.82], goal: [15.25, 4.65], time: 170, heading: 0, replaces: 73, speed: 1.2}
  - {start: [15.09, 5.68], goal: [-0.09, 5.71], time: 175.2, heading: 3.116, replaces: 75, speed: 1.2}
  - {start: [15.05, 5.92], goal: [-0.02, 3.33], time: 178.4, heading: 3.009, replaces: 77, speed: 1.2}
  - {start: [15.07, 5.44], goal: [-0.05, 4.83], time: 178.8, heading: 3.01, replaces: 78, speed: 1.2}
  - {start: [-0.11, 4.7], goal: [15.11, 4.56], time: 180.4, heading: -0.136, replaces: 80, speed: 1.2}
  - {start: [0.29, 3.91], goal: [15.4, 4.08], time: 180.8, heading: -0.016, replaces: 81, speed: 1.2}
  - {start: [7.79, 0.42], goal: [15.35, 5.01], time: 182, heading: 1.07, replaces: 82, speed: 1.2}
  - {start: [11.21, 0.42], goal: [15.38, 5.84], time: 183.2, heading: 1.278, replaces: 85, speed: 1.2}
  - {start: [15.15, 5.39], goal: [0.26, 5.36], time: 191.2, heading: -3.126, replaces: 86, speed: 1.2}
  - {start: [14.72, 6.14], goal: [-0.2, 5.91], time: 191.6, heading: 3.052, replaces: 87, speed: 1.2}
  - {start: [-0.1, 4.13], goal: [15.08, 5.12], time: 193.2, heading: 0.177, replaces: 90, speed: 0.88}
  - {start: [0.14, 4.92], goal: [15.44, 5.61], time: 193.2, heading: 0.02, replaces: 89, speed: 1.2}
  - {start: [0.03, 5.04], goal: [15.02, 5.8], time: 194.4, heading: 0.208, replaces: 93, speed: 1.2}
  - {start: [0.15, 4.47], goal: [15.13, 5.06], time: 194.8, heading: 0.066, replaces: 94, speed: 1.05}
  - {start: [1.15, 0.25], goal: [-0.23, 6.4], time: 205.6, heading: 1.208, replaces: 97, speed: 1.2}
  - {start: [14.95, 9.05], goal: [-0, 6.12], time: 208, heading: -2.573, replaces: 99, speed: 1.06}
  - {start: [-0.24, 5.75], goal: [15.37, 7.79], time: 211.6, heading: 0.321, replaces: 101, speed: 1.2}
  - {start: [-0.07, 4.59], goal: [15.03, 5.2], time: 211.6, heading: -0.057, replaces: 100, speed: 1.07}
  - {start: [14.84, 4.32], goal: [-0.11, 6.65], time: 220, heading: 3.142, replaces: 106, speed: 1.2}
  - {start: [0.01, 5.58], goal: [15.24, 4.31], time: 222.4, heading: 0.11, replaces: 107, speed: 1.2}
  - {start: [14.81, 4.23], goal: [-0.2, 4.87], time: 223.2, heading: -3.042, replaces: 110, speed: 1.2}
  - {start: [14.86, 4.55], goal: [-0.19, 5.08], time: 223.2, heading: -3.008, replaces: 109, speed: 1.2}
  - {start: [0.05, 4.88], goal: [15.02, 4.87], time: 223.2, heading: 0.154, replaces: 108, speed: 1.2}
  - {start: [-0.1, 4.47], goal: [15.56, 5.6], time: 224.4, heading: -0.014, replaces: 111, speed: 1.2}
  - {start: [0.16, 4.67], goal: [15.45, 3.96], time: 233.2, heading: -0.206, replaces: 114, speed: 1.2}
  - {start: [15.18, 4.36], goal: [0.09, 6.29], time: 245.6, heading: 3.064, replaces: 120, speed: 1.17}
  - {start: [14.9, 4.75], goal: [0.09, 6.74], time: 246.8, heading: 2.875, replaces: 121, speed: 1.2}
  - {start: [0.16, 8.7], goal: [15.22, 4.81], time: 250, heading: -0.957, replaces: 122, speed: 0.66}
  - {start: [0.1, 4.19], goal: [15.15, 3.84], time: 261.2, heading: 0.243, replaces: 128, speed: 1.2}
  - {start: [0.24, 5.02], goal: [15.37, 4.82], time: 261.2, heading: 0.264, replaces: 127, speed: 1.2}
  - {start: [-0.03, 5.44], goal: [14.96, 8.16], time: 262.8, heading: 0.482, replaces: 129, speed: 1.2}
  - {start: [0.19, 8.1], goal: [15.29, 5.45], time: 270.8, heading: -0.725, replaces: 131, speed: 0.87}
  - {start: [14.85, 5.76], goal: [-0.34, 4.99], time: 277.2, heading: 3.123, replaces: 132, speed: 1.2}
  - {start: [-0.14, 5.94], goal: [15.43, 5.72], time: 278, heading: 0.129, replaces: 134, speed: 1.2}
  - {start: [0.08, 5.01], goal: [15.25, 5.29], time: 278, heading: 0.202, replaces: 133, speed: 1.2}
  - {start: [0.21, 5.75], goal: [14.99, 5.3], time: 280, heading: -0.135, replaces: 135, speed: 1.11}
  - {start: [15.07, 7.89], goal: [0.07, 6.5], time: 281.2, heading: -2.785, replaces: 136, speed: 1.03}
  - {start: [0.26, 4.39], goal: [15.05, 4.2], time: 285.6, heading: 0.199, replaces: 137, speed: 1.09}
  - {start: [0.31, 4.9], goal: [15.26, 4.7], time: 294, heading: 0.135, replaces: 141, speed: 1.2}
  - {start: [-0.14, 5.5], goal: [15.31, 5.62], time: 294.4, heading: 0.149, replaces: 142, speed: 1.2}
  - {start: [-0.05, 4.56], goal: [15.33, 5.37], time: 299.2, heading: 0.149, replaces: 144, speed: 1.17}
  - {start: [0.21, 5.57], goal: [15.18, 5.98], time: 299.6, heading: 0.133, replaces: 145, speed: 1.08}
  - {start: [0.24, 4.19], goal: [15.31, 4.52], time: 300.4, heading: 0.063, replaces: 147, speed: 1.2}
  - {start: [15.03, 7.78], goal: [0.13, 6.84], time: 300.8, heading: -2.626, replaces: 148, speed: 1.09}
  - {start: [15.16, 4.13], goal: [0.08, 7.11], time: 307.2, heading: 3.098, replaces: 152, speed: 1.2}
  - {start: [14.99, 4.88], goal: [0.36, 9.44], time: 307.6, heading: 3.069, replaces: 153, speed: 1.2}
  - {start: [15.3, 4.65], goal: [-0.36, 4.16], time: 308.8, heading: -3.023, replaces: 155, speed: 1.2}
  - {start: [-0.1, 4.88], goal: [15.15, 4.25], time: 308.8, heading: 0.131, replaces: 154, speed: 1.2}
  - {start: [-0.08, 4.63], goal: [15.07, 4.75], time: 311.2, heading: 0.19, replaces: 157, speed: 1.2}
  - {start: [0.2, 4.82], goal: [15.19, 4.89], time: 311.2, heading: 0.276, replaces: 158, speed: 1.2}
  - {start: [14.98, 4.98], goal: [-0.09, 5.27], time: 316, heading: -3.09, replaces: 159, speed: 1.2}
  - {start: [0.15, 4.26], goal: [15.19, 4.6], time: 327.2, heading: 0.135, replaces: 162, speed: 1.2}
  - {start: [14.84, 5.94], goal: [-0.11, 6.71], time: 330, heading: 3.055, replaces: 164, speed: 1.2}
  - {start: [-0.08, 5.44], goal: [15.5, 5.58], time: 332.4, heading: 0.34, replaces: 170, speed: 1.2}
  - {start: [15.05, 7.96], goal: [0.18, 9.65], time: 332.4, heading: -2.842, replaces: 168, speed: 0.98}
  - {start: [0.27, 6.45], goal: [15.1, 5.32], time: 339.2, heading: -0.45, replaces: 173, speed: 1.02}
  - {start: [14.76, 4.14], goal: [0.01, 5.13], time: 355.2, heading: 3.023, replaces: 177, speed: 1.2}
  - {start: [14.69, 4.47], goal: [0.15, 5.6], time: 356, heading: 2.903, replaces: 178, speed: 1.2}
  - {start: [0.14, 10.11], goal: [-0.16, 5.15], time: 364.4, heading: -0.888, replaces: 179, speed: 0.61}
  - {start: [0.15, 4.08], goal: [15.13, 6.06], time: 368.4, heading: 0.029, replaces: 181, speed: 1.08}
delta: 0.05
predictor: {name: cv, model_set: zara2}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara2/test/crowds_zara02.txt
