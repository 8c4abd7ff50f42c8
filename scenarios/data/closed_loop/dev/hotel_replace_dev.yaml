# hotel_replace_dev: closed-loop episode set generated from hotel.yaml by
#   covnav scenarios generate hotel.yaml --protocol replace --part development --episodes 100 --seed 1
# 94 closed-loop episodes (covnav scenarios generate --protocol replace --part development, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 389 pedestrians 194 qualify; left out: 150 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 12 with an end in or beside a static obstacle or not connected, 25 with another pedestrian within 0.7 m of the start, 8 whose time limit (3.0 x length / v_max) ends after the recording. The development set: the pedestrians after the evaluation set's 100 in the seeded order.
# Static obstacles: the 179 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-hotel models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: hotel_replace_dev
map:
  bounds: {min: [-4.2, -11.3], max: [5.3, 5.3]}
  obstacles:
    - box: {center: [0.55, -11.05], half_extents: [4.75, 0.25]}
    - box: {center: [-1.95, -10.55], half_extents: [2.25, 0.25]}
    - box: {center: [4.8, -10.55], half_extents: [0.5, 0.25]}
    - box: {center: [-3.2, -10.05], half_extents: [1, 0.25]}
    - box: {center: [-3.45, -9.3], half_extents: [0.75, 0.5]}
    - box: {center: [-0.95, -9.55], half_extents: [0.25, 0.75]}
    - box: {center: [5.05, -9.3], half_extents: [0.25, 1]}
    - box: {center: [4.8, -8.05], half_extents: [0.5, 0.25]}
    - box: {center: [-3.7, -8.05], half_extents: [0.5, 0.75]}
    - box: {center: [-3.95, -6.55], half_extents: [0.25, 0.75]}
    - box: {center: [-3.7, -5.55], half_extents: [0.5, 0.25]}
    - box: {center: [-3.45, -4.55], half_extents: [0.75, 0.75]}
    - box: {center: [-3.7, -2.55], half_extents: [0.5, 1.25]}
    - box: {center: [-3.45, -0.8], half_extents: [0.75, 0.5]}
    - box: {center: [-3.7, 0.7], half_extents: [0.5, 1]}
    - box: {center: [5.05, -2.8], half_extents: [0.25, 5]}
    - box: {center: [-3.95, 2.2], half_extents: [0.25, 0.5]}
    - box: {center: [-3.7, 3.45], half_extents: [0.5, 0.75]}
    - box: {center: [-1.45, 3.95], half_extents: [0.25, 0.25]}
    - box: {center: [4.8, 3.2], half_extents: [0.5, 1]}
    - box: {center: [-2.7, 4.45], half_extents: [1.5, 0.25]}
    - box: {center: [4.05, 4.45], half_extents: [1.25, 0.25]}
    - box: {center: [0.55, 5.2], half_extents: [4.75, 0.5]}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [2.3, -4.59], goal: [-1.46, 2.17], time: 0, heading: 2.224, replaces: 3, speed: 1.2}
  - {start: [2.74, -2.5], goal: [2.53, 2.24], time: 0, heading: 1.543, replaces: 4, speed: 1.2}
  - {start: [1.25, 2.85], goal: [1.3, -8.48], time: 5.6, heading: -1.207, replaces: 12, speed: 0.56}
  - {start: [0.4, 2.98], goal: [0.83, -9.02], time: 5.6, heading: -1.648, replaces: 11, speed: 1.2}
  - {start: [1.01, 3.82], goal: [0.79, -8.19], time: 5.6, heading: -1.902, replaces: 13, speed: 0.85}
  - {start: [3.58, -5.93], goal: [2.27, 2.56], time: 6.8, heading: 1.753, replaces: 16, speed: 1.2}
  - {start: [4, -2.41], goal: [3.7, 2.92], time: 6.8, heading: 1.587, replaces: 14, speed: 1.2}
  - {start: [2.59, -6.3], goal: [2.2, 2.44], time: 17.2, heading: 1.61, replaces: 21, speed: 1.2}
  - {start: [3.53, -4.1], goal: [3.18, 1.84], time: 20, heading: 1.723, replaces: 26, speed: 1.2}
  - {start: [0.27, 2.65], goal: [1.85, -7.96], time: 20, heading: -1.069, replaces: 24, speed: 0.88}
  - {start: [2.38, -7.98], goal: [3.04, -1.23], time: 21.2, heading: 1.509, replaces: 27, speed: 1.2}
  - {start: [0.74, 3.69], goal: [1.04, -5.4], time: 23.6, heading: -1.45, replaces: 28, speed: 0.83}
  - {start: [2.22, 3.7], goal: [2.27, -3.64], time: 34.8, heading: -1.656, replaces: 32, speed: 1.2}
  - {start: [1.27, 1.88], goal: [2.26, -8.06], time: 45.6, heading: -1.513, replaces: 45, speed: 1.2}
  - {start: [0.92, 3.06], goal: [1.63, -5.78], time: 49.6, heading: -1.414, replaces: 51, speed: 1.2}
  - {start: [3.82, -1.39], goal: [3.21, 3.45], time: 59.2, heading: 1.783, replaces: 54, speed: 1.2}
  - {start: [3.02, -1.86], goal: [2.55, 2.99], time: 59.2, heading: 1.722, replaces: 53, speed: 1.2}
  - {start: [3.14, -3.22], goal: [2.57, 1.34], time: 66.8, heading: 1.687, replaces: 57, speed: 1.2}
  - {start: [1.76, 3.8], goal: [1.11, -1.02], time: 73.6, heading: -1.627, replaces: 59, speed: 1.2}
  - {start: [1.04, 4.06], goal: [0.83, -0.74], time: 73.6, heading: -1.73, replaces: 60, speed: 1.2}
  - {start: [2.66, 3.27], goal: [2.45, -9.73], time: 110.8, heading: -1.554, replaces: 71, speed: 1.2}
  - {start: [1.65, 2.7], goal: [0.33, -9.13], time: 124, heading: -1.44, replaces: 83, speed: 1.2}
  - {start: [1.22, 3.29], goal: [2.32, -8.25], time: 160, heading: -1.463, replaces: 97, speed: 0.93}
  - {start: [3.53, -4.78], goal: [3.22, 2], time: 160, heading: 1.508, replaces: 99, speed: 1.2}
  - {start: [3.28, -9.49], goal: [2.46, 3.01], time: 177.2, heading: 1.429, replaces: 107, speed: 0.35}
  - {start: [3.72, -8.77], goal: [3.42, 3.27], time: 187.6, heading: 1.588, replaces: 112, speed: 1.2}
  - {start: [-0.41, 0.66], goal: [-2.05, -6.42], time: 209.6, heading: -1.978, replaces: 115, speed: 1.2}
  - {start: [1.59, -4.09], goal: [1.33, 0.75], time: 209.6, heading: 1.78, replaces: 114, speed: 0.84}
  - {start: [0.59, 3.3], goal: [2.24, -9.24], time: 227.2, heading: -1.591, replaces: 120, speed: 1.2}
  - {start: [0.3, 1.67], goal: [-1.39, -3.32], time: 268.4, heading: -1.822, replaces: 131, speed: 1.01}
  - {start: [2.61, 3.32], goal: [3.03, -8.29], time: 274.8, heading: -1.506, replaces: 141, speed: 1.2}
  - {start: [2.21, -9.27], goal: [1.68, 1.74], time: 278.8, heading: 1.571, replaces: 146, speed: 1.2}
  - {start: [2.46, 2.98], goal: [2.53, -9.4], time: 278.8, heading: -1.477, replaces: 145, speed: 1.2}
  - {start: [2.08, -9.65], goal: [1.27, -0.3], time: 280.8, heading: 1.382, replaces: 148, speed: 1.2}
  - {start: [3.73, -6.03], goal: [3.53, -0.03], time: 280.8, heading: 1.36, replaces: 149, speed: 1.07}
  - {start: [2.25, -9.31], goal: [1.69, 3.27], time: 299.2, heading: 1.695, replaces: 157, speed: 1.2}
  - {start: [1.42, -9.38], goal: [1.01, 3.19], time: 299.2, heading: 1.521, replaces: 156, speed: 1.2}
  - {start: [3.34, -9.33], goal: [3.19, 2.91], time: 299.2, heading: 1.439, replaces: 158, speed: 1.2}
  - {start: [2.27, -9.71], goal: [2.35, 0.66], time: 300.8, heading: 1.54, replaces: 160, speed: 1.2}
  - {start: [1.12, 1.03], goal: [1.21, -5.21], time: 322, heading: -1.571, replaces: 167, speed: 1.2}
  - {start: [1.64, 2], goal: [1.29, -8.06], time: 370.4, heading: -1.591, replaces: 175, speed: 1.2}
  - {start: [0.95, 1.71], goal: [0.8, -8.61], time: 370.4, heading: -1.549, replaces: 174, speed: 1.15}
  - {start: [1.17, -9.88], goal: [2.01, 3.01], time: 376, heading: 1.51, replaces: 181, speed: 1.2}
  - {start: [1.89, -9.65], goal: [2.76, 3.23], time: 376, heading: 1.521, replaces: 182, speed: 1.2}
  - {start: [-1, -4.77], goal: [3.85, -3.55], time: 376.4, heading: 0.603, replaces: 183, speed: 1.2}
  - {start: [1.71, 2.67], goal: [1.39, -9.67], time: 376.8, heading: -1.506, replaces: 187, speed: 1.2}
  - {start: [0.45, 3.7], goal: [0.42, -9.37], time: 379.2, heading: -1.41, replaces: 193, speed: 1.2}
  - {start: [2.01, -9.81], goal: [1.75, 2.94], time: 382, heading: 1.608, replaces: 200, speed: 1.2}
  - {start: [2.78, -9.95], goal: [2.49, 2.87], time: 382, heading: 1.64, replaces: 201, speed: 1.2}
  - {start: [3.5, 0.27], goal: [3.65, -3.92], time: 385.2, heading: -1.69, replaces: 205, speed: 1.2}
  - {start: [0.36, -5.16], goal: [0.95, -9.26], time: 390.8, heading: -1.121, replaces: 213, speed: 0.81}
  - {start: [1.09, -3.46], goal: [0.24, 3.06], time: 400, heading: 1.917, replaces: 219, speed: 0.96}
  - {start: [3.4, 0.88], goal: [2.82, -9.24], time: 400.8, heading: -1.571, replaces: 220, speed: 1.2}
  - {start: [1.5, 4.07], goal: [1.77, -9.18], time: 402.4, heading: -1.727, replaces: 223, speed: 0.96}
  - {start: [0.5, 4.18], goal: [1.13, -8.44], time: 402.8, heading: -1.449, replaces: 224, speed: 1.03}
  - {start: [2.75, -9.51], goal: [3.47, 2.91], time: 410.4, heading: 1.258, replaces: 231, speed: 0.89}
  - {start: [0.93, -9.76], goal: [1.76, 3.75], time: 410.4, heading: 1.866, replaces: 230, speed: 1.2}
  - {start: [2.73, -9.75], goal: [1.83, 3.5], time: 416.8, heading: 1.744, replaces: 237, speed: 1.2}
  - {start: [3.04, -9.01], goal: [2.64, 3.22], time: 420.8, heading: 1.501, replaces: 240, speed: 1.2}
  - {start: [3.58, 2.97], goal: [3.06, -9.78], time: 434, heading: -1.775, replaces: 259, speed: 1.2}
  - {start: [1.15, -10.15], goal: [2.35, 2.61], time: 440.4, heading: 1.513, replaces: 263, speed: 1.2}
  - {start: [1.86, 3.35], goal: [1.66, -8.67], time: 446, heading: -1.553, replaces: 264, speed: 1.2}
  - {start: [1.98, 3.77], goal: [2.95, -8.57], time: 454.4, heading: -1.347, replaces: 268, speed: 1.2}
  - {start: [1.57, 3.49], goal: [2.13, -8.67], time: 454.4, heading: -1.508, replaces: 267, speed: 1.2}
  - {start: [1.57, 2.8], goal: [1.54, -3.41], time: 464.4, heading: -1.513, replaces: 272, speed: 1.2}
  - {start: [3.6, -9.28], goal: [3.37, -4.96], time: 476.8, heading: 1.554, replaces: 283, speed: 1.2}
  - {start: [3.1, -7.4], goal: [0.13, 3.49], time: 498, heading: 1.673, replaces: 288, speed: 1.2}
  - {start: [3.56, -4.17], goal: [3.91, 1.13], time: 509.6, heading: 1.49, replaces: 298, speed: 1.2}
  - {start: [2.36, -8.39], goal: [2.76, 2.71], time: 511.6, heading: 1.519, replaces: 300, speed: 1.2}
  - {start: [2.26, 3.62], goal: [2.19, -10.19], time: 519.2, heading: -1.539, replaces: 304, speed: 1.2}
  - {start: [1.14, 3.16], goal: [1.71, -9.94], time: 520.4, heading: -1.551, replaces: 306, speed: 1.2}
  - {start: [2.6, -8.67], goal: [1.8, -1.09], time: 522.4, heading: 1.833, replaces: 307, speed: 1.06}
  - {start: [3.11, -8.24], goal: [3.87, -0.89], time: 524, heading: 1.188, replaces: 308, speed: 1.2}
  - {start: [1.13, -10.03], goal: [-0.6, -3.43], time: 526.8, heading: 1.591, replaces: 315, speed: 1.2}
  - {start: [3.07, -7.17], goal: [2.99, -2.64], time: 549.2, heading: 1.674, replaces: 325, speed: 1.2}
  - {start: [2.39, -9.03], goal: [2.86, 1.1], time: 566.4, heading: 1.438, replaces: 329, speed: 1.2}
  - {start: [1.92, 1.63], goal: [1.68, -8.89], time: 566.4, heading: -1.583, replaces: 331, speed: 1.2}
  - {start: [1.34, 2.66], goal: [1.98, -7.1], time: 578, heading: -1.571, replaces: 337, speed: 1.2}
  - {start: [1.6, -9.16], goal: [2.72, 2.9], time: 592, heading: 1.542, replaces: 341, speed: 1.2}
  - {start: [1.6, 3.25], goal: [1.37, -6.75], time: 595.2, heading: -1.62, replaces: 343, speed: 1.2}
  - {start: [2.07, -10.06], goal: [3.55, 2.58], time: 598.4, heading: 1.522, replaces: 345, speed: 1.2}
  - {start: [2.27, 2.86], goal: [1.92, -7.24], time: 600.4, heading: -1.421, replaces: 346, speed: 1.2}
  - {start: [3.77, -4.99], goal: [3.66, 2.95], time: 604, heading: 1.497, replaces: 347, speed: 1.2}
  - {start: [1.61, -1.05], goal: [1.44, -8.88], time: 632.4, heading: -1.732, replaces: 354, speed: 0.94}
  - {start: [3.77, -6.98], goal: [4.12, -1.89], time: 636.8, heading: 1.55, replaces: 360, speed: 1.18}
  - {start: [1.69, 2.49], goal: [1.94, -9.92], time: 640.4, heading: -1.59, replaces: 362, speed: 1.2}
  - {start: [0.78, 1.89], goal: [1.5, -8.71], time: 646, heading: -1.487, replaces: 374, speed: 1.2}
  - {start: [2.43, 2.89], goal: [2.69, -8.67], time: 646.4, heading: -1.571, replaces: 377, speed: 1.2}
  - {start: [1.12, 2.68], goal: [1.45, -9.06], time: 646.4, heading: -1.593, replaces: 375, speed: 1.15}
  - {start: [3.88, -5.92], goal: [4.14, 0.78], time: 648.4, heading: 1.748, replaces: 379, speed: 1.2}
  - {start: [1.82, 3.63], goal: [1.98, -9.78], time: 650, heading: -1.415, replaces: 380, speed: 1.2}
  - {start: [3.84, -5.52], goal: [3.66, 2.96], time: 666.8, heading: 1.683, replaces: 396, speed: 1.2}
  - {start: [3.7, -2], goal: [3.15, 2.01], time: 703.6, heading: 1.592, replaces: 410, speed: 1.18}
  - {start: [3.63, -5.72], goal: [3.69, -0.87], time: 703.6, heading: 1.59, replaces: 411, speed: 1.2}
delta: 0.05
predictor: {name: cv, model_set: hotel}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: hotel/test/biwi_hotel.txt
