# zara2_crossing_dev: closed-loop episode set generated from zara2.yaml by
#   covnav scenarios generate zara2.yaml --part development --episodes 120 --seed 2
# 120 closed-loop episodes (covnav scenarios generate, seed 2), start times 3.6 .. 395.8 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 178 degrees.
# Static obstacles: the 554 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 1 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara2 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara2_crossing_dev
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
  - {start: [0.11, 7.95], goal: [2.04, 2.79], time: 6.55}
  - {start: [3.27, 4.1], goal: [1.78, 8.55], time: 9.01}
  - {start: [12.74, 8.33], goal: [12.85, 3.74], time: 10.36}
  - {start: [2.56, 3.77], goal: [0.22, 7.69], time: 14.8}
  - {start: [8.25, 0.5], goal: [8.25, 7.76], time: 18.59}
  - {start: [10.87, 7], goal: [8.21, 1.68], time: 20.43}
  - {start: [15.05, 7.24], goal: [14.82, 2.84], time: 24.5}
  - {start: [8.01, 4.52], goal: [8.98, 8.62], time: 28.49}
  - {start: [13.41, 5.67], goal: [14.37, 9.59], time: 32.83}
  - {start: [14.02, 5.63], goal: [12.93, 10.6], time: 34.41}
  - {start: [0.73, 8.12], goal: [1.14, 2.3], time: 36.37}
  - {start: [0.56, 6.81], goal: [0.12, 1.46], time: 42.49}
  - {start: [13.74, 6.55], goal: [10.57, 0.89], time: 45.88}
  - {start: [3.85, 6.92], goal: [5.42, 1.71], time: 47.3}
  - {start: [7.01, 7.23], goal: [8.4, 2.29], time: 52.56}
  - {start: [8.58, 1.12], goal: [9.71, 7.9], time: 53.34}
  - {start: [7.65, 1.75], goal: [7.51, 7.69], time: 57.51}
  - {start: [13.53, 10.42], goal: [14.76, 5.67], time: 62.16}
  - {start: [7.55, 4.76], goal: [5.99, 9.02], time: 65.55}
  - {start: [1.03, 5.74], goal: [0.59, 9.76], time: 67.76}
  - {start: [5.96, 2.71], goal: [4.79, 6.91], time: 70.2}
  - {start: [7.86, 2.64], goal: [7.66, 7.58], time: 75.33}
  - {start: [7.4, 1.74], goal: [7.54, 6.39], time: 77.57}
  - {start: [13, 9.61], goal: [12.37, 3.61], time: 81.22}
  - {start: [4.62, 7.35], goal: [5.32, 2.54], time: 83.65}
  - {start: [8.86, 8.48], goal: [9.66, 3.83], time: 86.87}
  - {start: [7.85, 3.97], goal: [10.3, 7.62], time: 90.77}
  - {start: [6.42, 8.76], goal: [6.17, 3.54], time: 93.62}
  - {start: [4.52, 4.03], goal: [4.57, 8.6], time: 97.47}
  - {start: [5.76, 8.78], goal: [7.34, 2.55], time: 100.87}
  - {start: [3.95, 8.3], goal: [1.22, 0.59], time: 104.47}
  - {start: [1, 0.24], goal: [0.89, 5.57], time: 105.99}
  - {start: [0.38, 0.23], goal: [1.43, 5.38], time: 108.2}
  - {start: [12.59, 8.13], goal: [10.8, 3.25], time: 114.36}
  - {start: [11.18, 4], goal: [9.9, 7.81], time: 116.58}
  - {start: [5.19, 4.22], goal: [4.7, 8.48], time: 118.85}
  - {start: [8.52, 8.56], goal: [7.02, 4.46], time: 121.93}
  - {start: [10.13, 7.55], goal: [11.12, 2.69], time: 127.71}
  - {start: [9.56, 9.08], goal: [7.51, 3.16], time: 128.39}
  - {start: [11.06, 3.8], goal: [9.45, 8.99], time: 132.43}
  - {start: [9.46, 8.47], goal: [6.86, 4.76], time: 134.65}
  - {start: [14.81, 7.53], goal: [15.09, 3.23], time: 137.94}
  - {start: [2.16, 7.19], goal: [1.41, 1.41], time: 143.55}
  - {start: [2.33, 3.66], goal: [0.25, 7.74], time: 145.37}
  - {start: [2.52, 3.66], goal: [2.61, 8.38], time: 149.93}
  - {start: [2.51, 3.77], goal: [4.34, 8.55], time: 150.96}
  - {start: [9.76, 7.95], goal: [8.84, 2.1], time: 155.27}
  - {start: [12.77, 6.64], goal: [10.99, 2.89], time: 159.06}
  - {start: [5.31, 1.7], goal: [4.64, 7.3], time: 161.06}
  - {start: [4.98, 3.03], goal: [6.79, 8.37], time: 164.81}
  - {start: [4.57, 4.19], goal: [6.86, 8.49], time: 168.9}
  - {start: [6.07, 8.99], goal: [5.38, 3.68], time: 171.88}
  - {start: [9.3, 8.85], goal: [10.45, 4.33], time: 176.4}
  - {start: [7.11, 0.7], goal: [3.78, 8.11], time: 177.76}
  - {start: [6.13, 9], goal: [7.62, 4.23], time: 182.51}
  - {start: [0.82, 1.13], goal: [2.87, 6.66], time: 186.23}
  - {start: [6.57, 2.6], goal: [5.13, 8.58], time: 187.77}
  - {start: [4.69, 3.48], goal: [6.91, 7.64], time: 190.11}
  - {start: [8.96, 8.32], goal: [7.93, 2.47], time: 196.21}
  - {start: [5.46, 7.74], goal: [6.08, 3.34], time: 197.52}
  - {start: [4.78, 8.49], goal: [6.68, 4], time: 199.81}
  - {start: [6.72, 8.29], goal: [6, 3.94], time: 204.05}
  - {start: [5.07, 8.56], goal: [6.35, 2.6], time: 208.45}
  - {start: [4.69, 8.65], goal: [6.7, 2.54], time: 210.35}
  - {start: [5.62, 3.9], goal: [5.75, 8.58], time: 213.34}
  - {start: [7.29, 2.12], goal: [8.55, 6.69], time: 217.22}
  - {start: [10.33, 1.84], goal: [10.26, 7.62], time: 219.78}
  - {start: [5.77, 8.54], goal: [5.44, 2.81], time: 223.93}
  - {start: [0.8, 1.13], goal: [0.91, 7.92], time: 227.13}
  - {start: [7.45, 1.64], goal: [6.02, 6.66], time: 229.45}
  - {start: [11.32, 0.24], goal: [11.72, 7.56], time: 233.78}
  - {start: [7.82, 8.67], goal: [8.29, 4.56], time: 238.03}
  - {start: [7.54, 0.92], goal: [5.74, 8.42], time: 240.79}
  - {start: [5.24, 8.3], goal: [8.08, 1.2], time: 243.88}
  - {start: [0.22, 9.96], goal: [1.32, 4.56], time: 245.96}
  - {start: [6.2, 8.16], goal: [7.5, 0.23], time: 251.84}
  - {start: [5.79, 3.04], goal: [6.16, 8.07], time: 254.46}
  - {start: [14.82, 6.77], goal: [13.68, 11.87], time: 256.54}
  - {start: [6.77, 1.63], goal: [5.59, 8.41], time: 259.14}
  - {start: [5.01, 2.82], goal: [7.35, 7.22], time: 262.55}
  - {start: [9.57, 8.53], goal: [11.58, 0.86], time: 265.25}
  - {start: [6.21, 7.55], goal: [5.96, 2.37], time: 270.55}
  - {start: [7.47, 7.36], goal: [6.33, 1.09], time: 273.95}
  - {start: [4.37, 0.69], goal: [7.84, 7.93], time: 277.92}
  - {start: [5.25, 8.36], goal: [7.84, 1.66], time: 279.6}
  - {start: [5.38, 8.27], goal: [6.68, 1.72], time: 284.18}
  - {start: [5.59, 1.86], goal: [8.18, 6.59], time: 286.27}
  - {start: [6, 8.01], goal: [6.17, 0.63], time: 290.32}
  - {start: [1.73, 1.87], goal: [0.41, 9.49], time: 293.66}
  - {start: [1.54, 7.75], goal: [1.27, 0.77], time: 294.96}
  - {start: [11.09, 2.77], goal: [9.54, 9.01], time: 298.31}
  - {start: [7.66, 6.31], goal: [6.09, 2.14], time: 302.55}
  - {start: [1.13, 7.19], goal: [2.12, 3.2], time: 307.07}
  - {start: [5.61, 1.8], goal: [6.49, 6.88], time: 310.21}
  - {start: [14.23, 3.71], goal: [12.46, 8.44], time: 313.57}
  - {start: [8.47, 3.56], goal: [6.7, 8.58], time: 316}
  - {start: [5.27, 8.53], goal: [7.69, 1.49], time: 319.24}
  - {start: [1.9, 2.8], goal: [3.77, 8.45], time: 322.75}
  - {start: [14.73, 8.14], goal: [12.88, 3.92], time: 325.08}
  - {start: [12.39, 4.25], goal: [14.57, 10.07], time: 330.22}
  - {start: [9.34, 2.16], goal: [10.37, 7.46], time: 331.21}
  - {start: [6.43, 2.16], goal: [6.49, 7.86], time: 334.84}
  - {start: [11.57, 5.24], goal: [9.54, 0.68], time: 338.23}
  - {start: [7.37, 1.85], goal: [6.32, 6.6], time: 343.15}
  - {start: [12, 3.47], goal: [11.21, 7.64], time: 344.47}
  - {start: [6.79, 0.35], goal: [5.22, 8.34], time: 347.02}
  - {start: [6.92, 7.29], goal: [5.11, 3.06], time: 352.32}
  - {start: [5.8, 2.32], goal: [7.88, 6.13], time: 354.16}
  - {start: [0.37, 4.6], goal: [1.1, 8.98], time: 359.58}
  - {start: [6.26, 2.72], goal: [6.59, 7.3], time: 360.89}
  - {start: [7.38, 8.15], goal: [5.47, 1.88], time: 363.3}
  - {start: [7.27, 6.95], goal: [4.7, 1.73], time: 368.92}
  - {start: [14.97, 4.76], goal: [12.92, 8.8], time: 370.79}
  - {start: [9.51, 9.15], goal: [8.46, 2.07], time: 375.42}
  - {start: [7.18, 6.78], goal: [6.47, 1.67], time: 377.34}
  - {start: [8.98, 3.01], goal: [6.89, 7.99], time: 380.61}
  - {start: [10.77, 1.99], goal: [10.59, 7.68], time: 383.28}
  - {start: [7.91, 6.72], goal: [6.78, 2.83], time: 387.1}
  - {start: [1.6, 3.43], goal: [3.32, 8.5], time: 389.91}
  - {start: [3.49, 3.95], goal: [2.37, 7.95], time: 392.86}
delta: 0.05
predictor: {name: cv, model_set: zara2}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara2/test/crowds_zara02.txt
