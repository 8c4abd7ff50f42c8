# hotel_replace: closed-loop episode set generated from hotel.yaml by
#   covnav scenarios generate hotel.yaml --protocol replace --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time, initial velocity: their first recorded one, capped at the robot's speed; removed from the crowd). Of 389 pedestrians 194 qualify; left out: 150 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 12 with an end in or beside a static obstacle or not connected, 25 with another pedestrian within 0.7 m of the start, 8 whose time limit (3.0 x length / v_max) ends after the recording. The evaluation set: the first 100 in the seeded order.
# Static obstacles: the 179 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-hotel models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: hotel_replace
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
  - {start: [3.13, -2.31], goal: [3.12, 2.91], time: 6.8, heading: 1.551, replaces: 15, speed: 1.2}
  - {start: [3.29, -6.77], goal: [3.44, 1.44], time: 9.2, heading: 1.571, replaces: 18, speed: 1.2}
  - {start: [1.42, -8.27], goal: [1.98, 1.56], time: 9.2, heading: 1.399, replaces: 17, speed: 1.2}
  - {start: [1.56, 2.44], goal: [1.66, -9.65], time: 16.4, heading: -1.687, replaces: 20, speed: 1.2}
  - {start: [2.24, -7.48], goal: [2.23, 2.33], time: 18.8, heading: 1.638, replaces: 23, speed: 1.2}
  - {start: [-0.67, 2.78], goal: [1.22, -7.67], time: 20, heading: -0.785, replaces: 25, speed: 0.78}
  - {start: [3.3, -2.46], goal: [3.45, 2.64], time: 34.8, heading: 1.586, replaces: 31, speed: 1.2}
  - {start: [2.94, -5.77], goal: [1.92, 2.38], time: 46.4, heading: 1.833, replaces: 48, speed: 1.2}
  - {start: [-1.09, -3.64], goal: [0.77, -8.64], time: 48.4, heading: -1.023, replaces: 49, speed: 1.2}
  - {start: [2.19, -1.87], goal: [1.82, 3.04], time: 59.2, heading: 1.773, replaces: 52, speed: 1.2}
  - {start: [2.43, -4.16], goal: [2.72, 2.94], time: 71.6, heading: 1.56, replaces: 58, speed: 1.2}
  - {start: [2.86, -5.31], goal: [2.35, 2.59], time: 74, heading: 1.614, replaces: 61, speed: 1.2}
  - {start: [3.24, -3.68], goal: [3.63, 2.93], time: 74, heading: 1.587, replaces: 62, speed: 1.2}
  - {start: [1.18, 3.75], goal: [2.61, -1.41], time: 76, heading: -1.531, replaces: 63, speed: 1.2}
  - {start: [2.63, -2.22], goal: [2.33, -6.47], time: 80, heading: -1.654, replaces: 66, speed: 1.2}
  - {start: [3.13, -7.14], goal: [2.36, 2.12], time: 84, heading: 1.471, replaces: 67, speed: 1.2}
  - {start: [3.05, -7.32], goal: [3.45, -0.05], time: 85.2, heading: 1.64, replaces: 68, speed: 1.2}
  - {start: [3.07, -9.21], goal: [1.98, -0.45], time: 85.2, heading: 1.61, replaces: 69, speed: 1.2}
  - {start: [1.95, 3.46], goal: [0.85, -9.9], time: 110.8, heading: -1.72, replaces: 72, speed: 1.2}
  - {start: [1.97, -3.91], goal: [2.25, -9.99], time: 136.4, heading: -1.34, replaces: 91, speed: 1.2}
  - {start: [1.98, 3.74], goal: [2.69, -7.62], time: 160, heading: -1.637, replaces: 96, speed: 0.75}
  - {start: [3.22, -8.86], goal: [-1.84, 0.49], time: 160, heading: 1.987, replaces: 100, speed: 1.2}
  - {start: [2.59, -9.52], goal: [1.76, 3.1], time: 177.2, heading: 1.385, replaces: 106, speed: 0.41}
  - {start: [2.56, 2.43], goal: [2.39, -9.84], time: 182.8, heading: -1.752, replaces: 110, speed: 1.2}
  - {start: [2.6, -4.18], goal: [2.1, 0.88], time: 209.6, heading: 1.688, replaces: 113, speed: 0.86}
  - {start: [2.7, -8.14], goal: [2.68, 2.15], time: 227.2, heading: 1.467, replaces: 122, speed: 1.2}
  - {start: [1.3, 3.75], goal: [3.13, -9.2], time: 227.2, heading: -1.7, replaces: 119, speed: 1.2}
  - {start: [1.86, 0.38], goal: [2.29, -4.75], time: 267.2, heading: -1.571, replaces: 128, speed: 1.2}
  - {start: [3.59, -4.85], goal: [0.98, 1.56], time: 268.4, heading: 1.917, replaces: 130, speed: 1.2}
  - {start: [1.83, 2.08], goal: [3.48, -9.63], time: 270.4, heading: -1.65, replaces: 132, speed: 1.2}
  - {start: [3.29, -3.01], goal: [2.32, -8.87], time: 272, heading: -1.991, replaces: 137, speed: 1.2}
  - {start: [2, 2.07], goal: [2.98, -9.59], time: 274.8, heading: -1.646, replaces: 140, speed: 1.2}
  - {start: [2.97, -1.62], goal: [-1.27, -5.29], time: 281.2, heading: -2.232, replaces: 150, speed: 0.29}
  - {start: [2.08, -4.13], goal: [1.2, 3.49], time: 299.2, heading: 1.571, replaces: 159, speed: 1.2}
  - {start: [2.52, -5.1], goal: [3.02, 0.91], time: 322, heading: 1.424, replaces: 166, speed: 1.2}
  - {start: [-0.11, -0.77], goal: [0.81, -5.87], time: 376.4, heading: -1.131, replaces: 186, speed: 1.2}
  - {start: [2.07, 3.85], goal: [1.84, -8.56], time: 378.4, heading: -1.519, replaces: 192, speed: 1.2}
  - {start: [2.07, 3.9], goal: [1.45, -7.91], time: 380, heading: -1.7, replaces: 196, speed: 1.2}
  - {start: [0.94, 4.05], goal: [0.93, -9.81], time: 383.6, heading: -1.373, replaces: 203, speed: 1.2}
  - {start: [1.26, 3.88], goal: [4, -7.19], time: 386.4, heading: -1.617, replaces: 206, speed: 1.08}
  - {start: [1.41, -10.01], goal: [4.19, -5.09], time: 391.6, heading: 1.03, replaces: 214, speed: 1.2}
  - {start: [2.85, -10.05], goal: [1.16, -3.83], time: 392.8, heading: 1.494, replaces: 215, speed: 0.98}
  - {start: [3.85, -6.02], goal: [3.78, 2.56], time: 401.6, heading: 1.631, replaces: 221, speed: 1.2}
  - {start: [1.62, -9.94], goal: [1.58, 1.69], time: 403.2, heading: 1.347, replaces: 226, speed: 1.13}
  - {start: [3.95, -6.52], goal: [2.3, 2.81], time: 403.2, heading: 2.135, replaces: 225, speed: 1.2}
  - {start: [1.72, 3.87], goal: [1.68, -8.56], time: 404.4, heading: -1.426, replaces: 227, speed: 1.2}
  - {start: [3.52, -10.01], goal: [3.05, 2.94], time: 410.4, heading: 1.764, replaces: 232, speed: 1.17}
  - {start: [2.63, 2.4], goal: [1.42, -8.07], time: 414.8, heading: -1.694, replaces: 234, speed: 1.2}
  - {start: [2.73, -9.7], goal: [2.62, 2.03], time: 422.8, heading: 1.557, replaces: 243, speed: 1.2}
  - {start: [2.84, -9.9], goal: [2.47, 3.39], time: 428.4, heading: 1.673, replaces: 254, speed: 1.2}
  - {start: [1.6, 4.1], goal: [1.81, -9.03], time: 428.8, heading: -1.804, replaces: 255, speed: 1.2}
  - {start: [-0.26, -2.83], goal: [3.94, -3.9], time: 431.2, heading: -0.107, replaces: 257, speed: 1.2}
  - {start: [1.27, 3.92], goal: [1.77, -8.3], time: 436, heading: -1.45, replaces: 261, speed: 1.2}
  - {start: [3.39, -9.44], goal: [3, 3.15], time: 440, heading: 1.468, replaces: 262, speed: 1.2}
  - {start: [0.78, 3], goal: [0.47, -7.82], time: 454, heading: -1.532, replaces: 265, speed: 1.2}
  - {start: [3.47, -5.26], goal: [3.78, 1.74], time: 454.8, heading: 1.524, replaces: 270, speed: 1.2}
  - {start: [3.69, -7.91], goal: [3.59, -0.57], time: 454.8, heading: 1.791, replaces: 271, speed: 1.2}
  - {start: [1.24, -9.96], goal: [2.06, -2.07], time: 464.4, heading: 1.558, replaces: 273, speed: 1.2}
  - {start: [3.75, -8.15], goal: [3.22, 0.69], time: 464.4, heading: 1.571, replaces: 274, speed: 1.2}
  - {start: [1.34, 4.05], goal: [1.28, -8.85], time: 470.8, heading: -1.726, replaces: 278, speed: 1.2}
  - {start: [0.28, 1.49], goal: [0.17, -9.49], time: 470.8, heading: -1.66, replaces: 277, speed: 1.2}
  - {start: [3.5, -8.7], goal: [3.09, 3.3], time: 471.6, heading: 1.537, replaces: 282, speed: 1.2}
  - {start: [3.66, -5.24], goal: [3.39, 3.62], time: 498, heading: 1.726, replaces: 287, speed: 1.2}
  - {start: [2.98, -7.11], goal: [0.92, 3.9], time: 499.2, heading: 1.571, replaces: 289, speed: 1.2}
  - {start: [3.58, -7.57], goal: [4.18, -3.07], time: 500, heading: 1.571, replaces: 290, speed: 1.2}
  - {start: [2.72, -8.62], goal: [2.42, 2.35], time: 500.4, heading: 1.676, replaces: 291, speed: 1.2}
  - {start: [3.72, -2.8], goal: [3.18, 2.58], time: 503.6, heading: 1.888, replaces: 295, speed: 1.2}
  - {start: [3.01, -8.85], goal: [3.38, 2.41], time: 511.6, heading: 1.518, replaces: 301, speed: 1.2}
  - {start: [3.46, -7.18], goal: [-3.06, 2.21], time: 511.6, heading: 1.52, replaces: 299, speed: 1.2}
  - {start: [2.74, -10.19], goal: [3.69, 1.81], time: 514.8, heading: 1.315, replaces: 302, speed: 1.2}
  - {start: [1.73, 3.4], goal: [1.68, -9.8], time: 526.8, heading: -1.54, replaces: 316, speed: 1.2}
  - {start: [1.64, 3.88], goal: [1.19, -9.57], time: 529.2, heading: -1.697, replaces: 319, speed: 1.2}
  - {start: [1.82, 2.92], goal: [1.95, -9.39], time: 532.8, heading: -1.302, replaces: 320, speed: 1.2}
  - {start: [1.68, 1.09], goal: [1.67, -5.83], time: 539.6, heading: -1.495, replaces: 324, speed: 1.2}
  - {start: [1.92, -1.68], goal: [1.91, -9.52], time: 549.6, heading: -1.631, replaces: 326, speed: 1.2}
  - {start: [2.75, 1.15], goal: [3.01, -9.39], time: 550, heading: -1.597, replaces: 328, speed: 1.2}
  - {start: [0.8, 0.05], goal: [0.67, -8.04], time: 566.4, heading: -1.651, replaces: 330, speed: 1.2}
  - {start: [1.09, 2.95], goal: [2.66, -8.3], time: 575.6, heading: -1.21, replaces: 335, speed: 1.2}
  - {start: [3.15, -5.23], goal: [2.65, 3.58], time: 576, heading: 1.571, replaces: 336, speed: 1.2}
  - {start: [2.42, -9.19], goal: [3.27, 2.72], time: 592, heading: 1.669, replaces: 340, speed: 1.2}
  - {start: [1.66, 4.05], goal: [0.85, -6.48], time: 598, heading: -1.463, replaces: 344, speed: 1.16}
  - {start: [3.04, -7.88], goal: [2.16, 1.27], time: 604, heading: 1.701, replaces: 349, speed: 1.2}
  - {start: [0.82, 3.36], goal: [1.06, -1.94], time: 605.6, heading: -1.585, replaces: 351, speed: 1.2}
  - {start: [1.19, 2.9], goal: [0.48, -9.62], time: 632.8, heading: -1.623, replaces: 355, speed: 1.2}
  - {start: [1.27, 3.15], goal: [1.1, -7.19], time: 634.4, heading: -1.433, replaces: 357, speed: 1.2}
  - {start: [2.7, -10.16], goal: [3.06, 0.82], time: 636, heading: 1.742, replaces: 358, speed: 1.2}
  - {start: [3.58, -9.8], goal: [3.64, 0.51], time: 636.4, heading: 1.675, replaces: 359, speed: 1.2}
  - {start: [2.25, 2.49], goal: [2.62, -9.88], time: 640.4, heading: -1.475, replaces: 363, speed: 1.2}
  - {start: [1.92, 3.47], goal: [0.98, -9.68], time: 640.8, heading: -1.781, replaces: 364, speed: 1.2}
  - {start: [3.38, -6.8], goal: [2.91, 3.33], time: 644.4, heading: 1.622, replaces: 367, speed: 1.2}
  - {start: [1.84, 2.87], goal: [2.07, -8.88], time: 646.4, heading: -1.592, replaces: 376, speed: 1.18}
  - {start: [1.56, 3.74], goal: [1.54, -9.65], time: 653.6, heading: -1.486, replaces: 384, speed: 1.2}
  - {start: [0.87, 4.04], goal: [1.55, -9.42], time: 655.2, heading: -1.245, replaces: 385, speed: 1.2}
  - {start: [0.77, -9.65], goal: [0.63, 3.68], time: 657.6, heading: 1.558, replaces: 387, speed: 1.2}
  - {start: [3.34, -10.19], goal: [2.98, -2.59], time: 662.8, heading: 1.951, replaces: 391, speed: 1.2}
  - {start: [3.92, -4.09], goal: [-1.37, -4.39], time: 663.6, heading: -2.723, replaces: 392, speed: 0.98}
  - {start: [2.05, 3.59], goal: [1.72, -9.02], time: 664.4, heading: -1.397, replaces: 395, speed: 1.2}
  - {start: [0.89, 2.94], goal: [1.52, -8.37], time: 668.8, heading: -1.552, replaces: 399, speed: 1.2}
  - {start: [2.02, 2.65], goal: [2.51, -8.57], time: 668.8, heading: -1.685, replaces: 398, speed: 1.2}
  - {start: [0.99, -3.39], goal: [1.23, 2.74], time: 702, heading: 1.555, replaces: 408, speed: 1.2}
delta: 0.05
predictor: {name: cv, model_set: hotel}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: hotel/test/biwi_hotel.txt
