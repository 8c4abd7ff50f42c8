# zara1_crossing_dev: closed-loop episode set generated from zara1.yaml by
#   covnav scenarios generate zara1.yaml --part development --episodes 120 --seed 2
# 120 closed-loop episodes (covnav scenarios generate, seed 2), start times 3.2 .. 335.4 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 178 degrees.
# Static obstacles: the 550 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara1 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara1_crossing_dev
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
  - {start: [0.7, 3.72], goal: [0.4, 8.68], time: 5.7}
  - {start: [4.39, 7.4], goal: [4.02, 2.82], time: 6.13}
  - {start: [8.15, 7.02], goal: [9.99, 2.84], time: 9.92}
  - {start: [9.99, 0.76], goal: [12, 6.25], time: 11.64}
  - {start: [9.79, 6.47], goal: [9.82, 1.56], time: 15.37}
  - {start: [5.01, 6.84], goal: [3.4, 3.12], time: 19.65}
  - {start: [5.86, 2.3], goal: [6.97, 6.91], time: 21.28}
  - {start: [5.36, 3.43], goal: [4.36, 7.41], time: 23.32}
  - {start: [3.42, 3.56], goal: [2.23, 7.51], time: 26.21}
  - {start: [12.09, 8.31], goal: [9.2, 2.47], time: 30.79}
  - {start: [11.46, 4.16], goal: [12.44, 8.68], time: 32.18}
  - {start: [9.46, 2.48], goal: [12.6, 8.04], time: 36}
  - {start: [12.46, 8.73], goal: [13.3, 3.86], time: 39.04}
  - {start: [10.38, 1.42], goal: [10.56, 6.07], time: 40.94}
  - {start: [9.51, 0.53], goal: [10.37, 5.04], time: 44.28}
  - {start: [6.06, 2.18], goal: [5.7, 6.95], time: 46.09}
  - {start: [6.81, 6.43], goal: [4.96, 2.69], time: 48.77}
  - {start: [9.4, 2.3], goal: [12.79, 9.75], time: 52.65}
  - {start: [12.37, 2.01], goal: [10.44, 6.03], time: 53.14}
  - {start: [2.78, 6.8], goal: [4.55, 2.78], time: 57.86}
  - {start: [10.55, 0.91], goal: [13.42, 7.02], time: 59.54}
  - {start: [0.89, 2.35], goal: [1.93, 7.39], time: 63.53}
  - {start: [5.54, 2.49], goal: [3.4, 7.27], time: 64.94}
  - {start: [4.94, 7.46], goal: [6.52, 2.62], time: 68.78}
  - {start: [4.88, 7.33], goal: [6, 2.52], time: 70.23}
  - {start: [6.54, 7.24], goal: [6, 3.17], time: 72.7}
  - {start: [5.99, 3.06], goal: [6.56, 7.35], time: 75.87}
  - {start: [9.26, 2.54], goal: [12.91, 9.08], time: 80.06}
  - {start: [12.99, 6.75], goal: [13.89, 2.79], time: 81.68}
  - {start: [10.2, 1], goal: [11.97, 9.55], time: 86.05}
  - {start: [10.63, 5.99], goal: [11.74, 1.99], time: 88.31}
  - {start: [11.77, 0.63], goal: [12.47, 7.37], time: 89.57}
  - {start: [14.99, 7.09], goal: [12.31, 2.27], time: 92.57}
  - {start: [14.89, 7.42], goal: [12.09, 1.89], time: 96.12}
  - {start: [14.58, 6.56], goal: [13.39, 2.63], time: 98.77}
  - {start: [7.32, 2.68], goal: [6.77, 7.04], time: 102.19}
  - {start: [1.5, 6.57], goal: [0.42, 2.57], time: 104.88}
  - {start: [6.18, 7.53], goal: [4.36, 3.83], time: 106.34}
  - {start: [12.13, 1.62], goal: [14.89, 6.44], time: 109.57}
  - {start: [11.06, 0.38], goal: [13.21, 8.08], time: 112.29}
  - {start: [13.55, 9.29], goal: [9.14, 0.51], time: 114.63}
  - {start: [9.06, 6.59], goal: [9.3, 2.58], time: 116.8}
  - {start: [8.5, 5.74], goal: [6.42, 1.38], time: 122.2}
  - {start: [2.1, 7.44], goal: [2.2, 3.19], time: 122.63}
  - {start: [11.39, 1.07], goal: [9.57, 5.55], time: 126.97}
  - {start: [11.48, 6.19], goal: [12.35, 2.16], time: 128.06}
  - {start: [6.08, 5.47], goal: [7.1, 0.27], time: 131.48}
  - {start: [10.4, 0.73], goal: [8.71, 6.48], time: 134.04}
  - {start: [11.83, 6.37], goal: [11.96, 2.21], time: 136.2}
  - {start: [11.89, 0.6], goal: [12.23, 4.79], time: 140.17}
  - {start: [13.59, 7.58], goal: [14.49, 2.64], time: 142.47}
  - {start: [10.56, 2.41], goal: [12.31, 8.02], time: 146.91}
  - {start: [2.19, 7.14], goal: [3.03, 2.61], time: 149.75}
  - {start: [11.8, 6.58], goal: [12.42, 1.91], time: 151.56}
  - {start: [9.28, 6.19], goal: [7.01, 0.3], time: 152.93}
  - {start: [9.84, 6.49], goal: [10.45, 2.49], time: 156.9}
  - {start: [13.02, 7.17], goal: [11.3, 1.97], time: 159.03}
  - {start: [11.93, 2.39], goal: [13.14, 10.79], time: 162.83}
  - {start: [13.25, 2.97], goal: [13.03, 9.49], time: 164.78}
  - {start: [13.27, 11.25], goal: [12.51, 3.49], time: 166.38}
  - {start: [11.92, 2.82], goal: [13.74, 9.08], time: 167.97}
  - {start: [12.97, 9.95], goal: [11.17, 2.15], time: 170.57}
  - {start: [2.32, 5.99], goal: [1.38, 2.07], time: 172.31}
  - {start: [11.53, 0.63], goal: [9.55, 5.53], time: 175.6}
  - {start: [8.47, 6.86], goal: [9.12, 0.99], time: 180.33}
  - {start: [13.4, 9.72], goal: [11.32, 0.42], time: 181}
  - {start: [13.16, 3.59], goal: [12.67, 9.18], time: 185}
  - {start: [9.56, 1.22], goal: [8.06, 6.93], time: 186.29}
  - {start: [11.51, 2.88], goal: [14.16, 7.72], time: 189.86}
  - {start: [5.21, 2.91], goal: [3.36, 7.51], time: 193.06}
  - {start: [3.09, 7.55], goal: [1.32, 2.26], time: 196.79}
  - {start: [14.78, 2.43], goal: [13.64, 9.64], time: 198.29}
  - {start: [13.23, 10.55], goal: [14.59, 2.94], time: 201.81}
  - {start: [12.31, 1.61], goal: [11.71, 6.1], time: 203.22}
  - {start: [9.38, 2.34], goal: [11.41, 6.04], time: 207.56}
  - {start: [13.84, 8.98], goal: [14.93, 4.41], time: 208.47}
  - {start: [6.24, 6.38], goal: [7.15, 0.13], time: 211.01}
  - {start: [1.59, 7.52], goal: [1.82, 3.49], time: 215.9}
  - {start: [13.71, 8.77], goal: [11.66, 0.51], time: 217.55}
  - {start: [6.97, 2.89], goal: [8.44, 6.99], time: 219.71}
  - {start: [11.6, 0.57], goal: [10.81, 5.69], time: 223.93}
  - {start: [1.86, 2.62], goal: [0.85, 6.62], time: 226.57}
  - {start: [0.67, 8.51], goal: [1.1, 3.07], time: 227.86}
  - {start: [13.37, 6.38], goal: [11.46, 1.35], time: 232.34}
  - {start: [6.46, 7.53], goal: [6.13, 3.34], time: 233.87}
  - {start: [7.08, 0.57], goal: [7.84, 6.02], time: 238.1}
  - {start: [14.16, 2.8], goal: [12.17, 9.6], time: 240.07}
  - {start: [13.7, 2.85], goal: [13.51, 8.18], time: 243.63}
  - {start: [6.9, 0.56], goal: [8.72, 6.31], time: 246.03}
  - {start: [7.45, 2.85], goal: [5.85, 7.29], time: 247.02}
  - {start: [1.94, 6.21], goal: [0.97, 1.69], time: 249.6}
  - {start: [11.29, 5.07], goal: [11.87, 0.51], time: 253.21}
  - {start: [10.66, 1.64], goal: [11.79, 5.5], time: 256.16}
  - {start: [9.15, 2.61], goal: [12.18, 8.78], time: 258.78}
  - {start: [7.92, 6.27], goal: [10.2, 1.04], time: 261.37}
  - {start: [13.48, 10.01], goal: [13.68, 2.87], time: 265.07}
  - {start: [3.37, 7.58], goal: [1.14, 2.12], time: 267.02}
  - {start: [1.25, 2], goal: [0.48, 9.09], time: 269.11}
  - {start: [1.33, 7.67], goal: [1.68, 3.19], time: 272.19}
  - {start: [0.48, 2.31], goal: [2.69, 7.02], time: 276.82}
  - {start: [2.06, 7.09], goal: [4.19, 2.73], time: 278.48}
  - {start: [6.48, 1.34], goal: [4.7, 6.65], time: 282.15}
  - {start: [8.15, 6.97], goal: [8.32, 2.85], time: 284.99}
  - {start: [12.94, 2.48], goal: [14.94, 6.9], time: 288.26}
  - {start: [14.94, 7.24], goal: [13.67, 3.29], time: 290.88}
  - {start: [9.28, 0.14], goal: [12.39, 6.09], time: 291.42}
  - {start: [10.59, 0.55], goal: [9.88, 5.36], time: 296.6}
  - {start: [8.92, 0.27], goal: [7.09, 5.03], time: 297.91}
  - {start: [5.07, 7.49], goal: [6.21, 2.08], time: 300.46}
  - {start: [2.04, 7.45], goal: [2.47, 2.8], time: 303.61}
  - {start: [10.33, 1.23], goal: [14.06, 7.88], time: 306.58}
  - {start: [4.34, 2.87], goal: [6.69, 7.23], time: 309.62}
  - {start: [5.01, 7.28], goal: [6.86, 2.54], time: 310.57}
  - {start: [7.35, 0.31], goal: [6.61, 6.18], time: 313.87}
  - {start: [11.87, 0.88], goal: [10.71, 5.24], time: 318.22}
  - {start: [14.35, 7.55], goal: [11.14, 0.84], time: 318.45}
  - {start: [10.86, 1.31], goal: [10.9, 5.63], time: 320.87}
  - {start: [12.07, 1.73], goal: [11.39, 6], time: 322.64}
  - {start: [13.36, 6.47], goal: [14.92, 2.25], time: 324.51}
  - {start: [8.04, 7.03], goal: [6.99, 1.03], time: 333.47}
delta: 0.05
predictor: {name: cv, model_set: zara1}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara1/test/crowds_zara01.txt
