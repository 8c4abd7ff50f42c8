# zara1_replace: closed-loop episode set generated from zara1.yaml by
#   covnav scenarios generate zara1.yaml --protocol replace --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 148 pedestrians 104 qualify; left out: 1 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 25 with an end in or beside a static obstacle or not connected, 12 with another pedestrian within 0.7 m of the start, 6 whose time limit (3.0 x length / v_max) ends after the recording. The evaluation set: the first 100 in the seeded order.
# Static obstacles: the 550 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara1 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara1_replace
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
  - {start: [6.31, 3.84], goal: [15.09, 3.37], time: 0, heading: -0.313, replaces: 7, speed: 1.2}
  - {start: [8.12, 3.46], goal: [13.66, 10.96], time: 0, heading: -0.092, replaces: 6, speed: 1.2}
  - {start: [11.91, 4.44], goal: [-0.02, 6.56], time: 0, heading: 2.961, replaces: 3, speed: 1.04}
  - {start: [11.83, 5.16], goal: [0.29, 7.2], time: 0, heading: 3.016, replaces: 4, speed: 1.12}
  - {start: [4.34, 7.35], goal: [0.19, 6.91], time: 0, heading: -0.336, replaces: 8, speed: 0.58}
  - {start: [15.24, 3.67], goal: [0.27, 3.51], time: 0.8, heading: -2.911, replaces: 9, speed: 1.2}
  - {start: [0.34, 6.98], goal: [15.16, 6.27], time: 4.8, heading: -0.328, replaces: 10, speed: 0.77}
  - {start: [14.89, 3.24], goal: [0.28, 5.71], time: 13.2, heading: 3.127, replaces: 13, speed: 1.2}
  - {start: [15.04, 3.8], goal: [-0.09, 6.1], time: 13.2, heading: 3.061, replaces: 12, speed: 1.2}
  - {start: [15.07, 4.01], goal: [0.06, 5.93], time: 18.4, heading: 3.08, replaces: 15, speed: 1.2}
  - {start: [14.69, 3.25], goal: [0.23, 5.76], time: 18.4, heading: 3.039, replaces: 14, speed: 1.2}
  - {start: [0.26, 7.24], goal: [14.79, 4.43], time: 19.6, heading: -0.906, replaces: 16, speed: 0.36}
  - {start: [0.36, 8.74], goal: [14.99, 4.54], time: 34, heading: -1.122, replaces: 22, speed: 0.63}
  - {start: [14.86, 6.61], goal: [0.2, 4.04], time: 43.2, heading: -2.861, replaces: 23, speed: 1.2}
  - {start: [15.31, 2.91], goal: [0.37, 2.8], time: 43.6, heading: 3.128, replaces: 24, speed: 1.2}
  - {start: [0.41, 3.29], goal: [15.16, 3.37], time: 46.4, heading: 0.24, replaces: 26, speed: 1.2}
  - {start: [15.23, 6.95], goal: [0.07, 9.15], time: 52, heading: -2.918, replaces: 27, speed: 1.2}
  - {start: [0.12, 5.76], goal: [14.96, 4.68], time: 62, heading: -0.083, replaces: 29, speed: 1.2}
  - {start: [0.12, 4.89], goal: [14.86, 3.81], time: 62, heading: -0.019, replaces: 28, speed: 1.2}
  - {start: [15.01, 4.56], goal: [0.38, 4.14], time: 62.4, heading: -3.127, replaces: 30, speed: 1.2}
  - {start: [14.61, 3.78], goal: [0.26, 3.25], time: 62.8, heading: 3.028, replaces: 31, speed: 1.2}
  - {start: [0.04, 4.03], goal: [14.83, 3.8], time: 66.4, heading: 0.049, replaces: 32, speed: 1.2}
  - {start: [-0.02, 4.84], goal: [14.91, 4.63], time: 66.4, heading: 0.019, replaces: 33, speed: 1.19}
  - {start: [0.21, 7.03], goal: [14.97, 4.41], time: 72.8, heading: -0.479, replaces: 34, speed: 0.53}
  - {start: [0.17, 5.77], goal: [15.04, 3.43], time: 74, heading: -0.44, replaces: 35, speed: 0.58}
  - {start: [0.41, 5.27], goal: [14.5, 3.16], time: 81.2, heading: -0.273, replaces: 36, speed: 1.2}
  - {start: [14.71, 4.73], goal: [0.44, 9.07], time: 83.2, heading: 2.799, replaces: 37, speed: 1.2}
  - {start: [14.97, 4.48], goal: [0.12, 3.61], time: 100.8, heading: 3.026, replaces: 38, speed: 1.2}
  - {start: [15.04, 3.84], goal: [0.07, 7.16], time: 114.8, heading: 3.013, replaces: 40, speed: 1.2}
  - {start: [14.74, 4.6], goal: [0.13, 5.3], time: 121.2, heading: 3.069, replaces: 43, speed: 1.2}
  - {start: [0.3, 4.87], goal: [14.87, 3.67], time: 121.6, heading: -0.053, replaces: 44, speed: 1.2}
  - {start: [0.11, 4.16], goal: [15.33, 2.96], time: 121.6, heading: -0.182, replaces: 45, speed: 1.2}
  - {start: [0.45, 3.27], goal: [15.33, 3.21], time: 125.2, heading: 0.149, replaces: 47, speed: 1.1}
  - {start: [0.54, 4], goal: [15.14, 4.01], time: 125.2, heading: 0.078, replaces: 46, speed: 1.2}
  - {start: [0.29, 3.44], goal: [14.95, 3.03], time: 127.6, heading: -0.085, replaces: 48, speed: 1.2}
  - {start: [14.91, 4.47], goal: [0.62, 7.27], time: 128.4, heading: 2.883, replaces: 50, speed: 1.2}
  - {start: [14.77, 3.59], goal: [0.33, 6.77], time: 128.4, heading: 2.965, replaces: 49, speed: 1.2}
  - {start: [0.43, 3.24], goal: [15.19, 2.57], time: 133.6, heading: -0.015, replaces: 51, speed: 1.2}
  - {start: [0.27, 6.79], goal: [14.91, 3.3], time: 134.8, heading: -0.212, replaces: 53, speed: 1.2}
  - {start: [0.01, 4.07], goal: [15.26, 2.85], time: 134.8, heading: -0.074, replaces: 52, speed: 1.2}
  - {start: [0.15, 8.46], goal: [15.12, 4.4], time: 143.2, heading: -1.171, replaces: 56, speed: 0.91}
  - {start: [14.86, 4.75], goal: [0.27, 6.3], time: 145.2, heading: 2.692, replaces: 58, speed: 1.06}
  - {start: [0.21, 6.31], goal: [15.23, 3.74], time: 146.4, heading: -0.713, replaces: 57, speed: 1.2}
  - {start: [15.29, 2.8], goal: [11, -0.22], time: 152, heading: -2.981, replaces: 63, speed: 1.15}
  - {start: [15.16, 6.9], goal: [-0.04, 6.74], time: 172.4, heading: -2.947, replaces: 67, speed: 1.12}
  - {start: [0.08, 3.93], goal: [14.93, 6.41], time: 174, heading: 0.118, replaces: 68, speed: 1.11}
  - {start: [0.17, 5.57], goal: [3.8, 2.8], time: 181.2, heading: -0.671, replaces: 71, speed: 1.2}
  - {start: [0.52, 4.11], goal: [14.84, 4.61], time: 186.8, heading: 0.102, replaces: 72, speed: 1.2}
  - {start: [15.27, 4.35], goal: [0.13, 8.03], time: 192.8, heading: 3.009, replaces: 75, speed: 1.2}
  - {start: [15.02, 3.89], goal: [0.32, 5.24], time: 200, heading: 3.124, replaces: 76, speed: 0.98}
  - {start: [14.92, 7.48], goal: [0.22, 7.51], time: 201.2, heading: -2.368, replaces: 77, speed: 1.15}
  - {start: [0, 3.86], goal: [14.89, 2.6], time: 203.6, heading: 0.163, replaces: 80, speed: 1.2}
  - {start: [15.17, 6.99], goal: [0.19, 4.11], time: 203.6, heading: -2.962, replaces: 81, speed: 0.84}
  - {start: [15.07, 6.11], goal: [0.31, 3.53], time: 204, heading: 3.078, replaces: 82, speed: 0.63}
  - {start: [0.34, 2.91], goal: [15.04, 3.13], time: 204.8, heading: -0.025, replaces: 85, speed: 0.86}
  - {start: [0.15, 6.73], goal: [15.07, 3.6], time: 205.2, heading: -0.681, replaces: 83, speed: 1.11}
  - {start: [0.19, 5.8], goal: [15.05, 2.58], time: 206, heading: -0.432, replaces: 84, speed: 1.2}
  - {start: [0.41, 3.61], goal: [15.12, 3.2], time: 211.6, heading: 0.032, replaces: 86, speed: 1.2}
  - {start: [12.08, 12.39], goal: [0.46, 8.43], time: 213.6, heading: -1.614, replaces: 90, speed: 0.6}
  - {start: [15.15, 3.09], goal: [-0, 3.24], time: 214.8, heading: 2.916, replaces: 92, speed: 1.2}
  - {start: [15.05, 4.23], goal: [0.04, 4.21], time: 214.8, heading: 2.999, replaces: 91, speed: 1.08}
  - {start: [14.92, 3.33], goal: [0.18, 7.06], time: 216.4, heading: 2.843, replaces: 94, speed: 1.16}
  - {start: [14.77, 4.16], goal: [0.47, 8.69], time: 216.8, heading: 2.906, replaces: 95, speed: 1.12}
  - {start: [0.32, 3.58], goal: [15.18, 3.55], time: 217.2, heading: -0.054, replaces: 97, speed: 1.2}
  - {start: [0.32, 2.63], goal: [14.78, 3.19], time: 217.2, heading: 0.044, replaces: 96, speed: 1.2}
  - {start: [0.26, 4.94], goal: [15.1, 6.28], time: 234.4, heading: -0.067, replaces: 100, speed: 0.91}
  - {start: [0.48, 5.8], goal: [14.82, 7.18], time: 234.4, heading: -0.017, replaces: 99, speed: 1.02}
  - {start: [14.69, 3.53], goal: [0.24, 3.37], time: 239.2, heading: 3.026, replaces: 102, speed: 1.2}
  - {start: [0.36, 8.04], goal: [15.12, 4.49], time: 242.8, heading: -0.594, replaces: 104, speed: 1.11}
  - {start: [0.13, 7.06], goal: [14.83, 3.66], time: 242.8, heading: -0.489, replaces: 103, speed: 1.04}
  - {start: [15.15, 4.06], goal: [0.26, 4.79], time: 245.2, heading: 2.997, replaces: 105, speed: 1.2}
  - {start: [14.78, 3.21], goal: [0.28, 3.9], time: 245.6, heading: 3.082, replaces: 106, speed: 1.2}
  - {start: [0.14, 2.48], goal: [14.91, 2.42], time: 251.2, heading: -0.026, replaces: 107, speed: 1.2}
  - {start: [0.22, 3.08], goal: [15.13, 3.56], time: 251.6, heading: -0.014, replaces: 108, speed: 1.2}
  - {start: [0.4, 2.56], goal: [14.63, 2.7], time: 256, heading: 0.084, replaces: 110, speed: 1.2}
  - {start: [0.45, 3.41], goal: [15.19, 3.39], time: 256, heading: 0, replaces: 109, speed: 1.2}
  - {start: [14.88, 4.44], goal: [0.32, 4.63], time: 260.4, heading: 2.738, replaces: 112, speed: 1.16}
  - {start: [0.21, 6.95], goal: [15.12, 7.05], time: 261.2, heading: -0.038, replaces: 115, speed: 1.2}
  - {start: [0.32, 6.23], goal: [14.97, 6.31], time: 261.2, heading: -0.113, replaces: 114, speed: 1.1}
  - {start: [0.27, 3.68], goal: [14.89, 5.45], time: 261.2, heading: 0.127, replaces: 116, speed: 1.06}
  - {start: [0.53, 4.68], goal: [14.91, 4.3], time: 264, heading: -0.013, replaces: 117, speed: 1.07}
  - {start: [0.56, 3.84], goal: [15.18, 3.51], time: 264.4, heading: 0.08, replaces: 118, speed: 1.1}
  - {start: [14.99, 3.72], goal: [0.28, 2.78], time: 270.8, heading: -3.126, replaces: 119, speed: 1.2}
  - {start: [0.71, 3.95], goal: [14.94, 4.51], time: 272.4, heading: 0.2, replaces: 120, speed: 0.65}
  - {start: [0.16, 3.22], goal: [14.99, 3.63], time: 272.4, heading: -0.019, replaces: 121, speed: 0.97}
  - {start: [0.23, 3.17], goal: [14.91, 3.39], time: 279.2, heading: 0.328, replaces: 122, speed: 1.2}
  - {start: [-0.05, 4.27], goal: [14.68, 4.49], time: 279.2, heading: 0.238, replaces: 123, speed: 1.2}
  - {start: [0.15, 3.29], goal: [15.16, 3.72], time: 280.4, heading: 0.046, replaces: 125, speed: 1.2}
  - {start: [0.4, 3.91], goal: [14.91, 4.4], time: 280.4, heading: 0.114, replaces: 124, speed: 1.2}
  - {start: [14.77, 3.06], goal: [0.3, 6.52], time: 293.2, heading: 2.811, replaces: 127, speed: 1.17}
  - {start: [14.67, 4.59], goal: [0.21, 7.04], time: 293.6, heading: -3.033, replaces: 128, speed: 0.92}
  - {start: [14.92, 4.18], goal: [0.11, 5.58], time: 294.4, heading: -2.804, replaces: 130, speed: 1.2}
  - {start: [15.01, 4.22], goal: [-0.06, 5.17], time: 300, heading: 3.006, replaces: 131, speed: 1.2}
  - {start: [0.08, 3.31], goal: [14.82, 3.7], time: 305.2, heading: 0.028, replaces: 132, speed: 1.2}
  - {start: [15.13, 4.62], goal: [0.37, 8.95], time: 306.8, heading: 3.08, replaces: 133, speed: 1.2}
  - {start: [14.93, 3.52], goal: [0.03, 7.79], time: 308, heading: 3.052, replaces: 134, speed: 1.2}
  - {start: [0.14, 2.86], goal: [15.13, 3.01], time: 310.4, heading: 0.105, replaces: 135, speed: 0.88}
  - {start: [-0.05, 3.81], goal: [15.11, 4.21], time: 310.8, heading: 0.046, replaces: 136, speed: 1.1}
  - {start: [8.85, -0.16], goal: [14.96, 3.51], time: 320.4, heading: 0.659, replaces: 137, speed: 0.76}
  - {start: [8.12, -0.28], goal: [15.09, 4.46], time: 320.4, heading: 0.902, replaces: 138, speed: 0.99}
delta: 0.05
predictor: {name: cv, model_set: zara1}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara1/test/crowds_zara01.txt
