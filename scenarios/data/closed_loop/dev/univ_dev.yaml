# univ_crossing_dev: closed-loop episode set generated from univ.yaml by
#   covnav scenarios generate univ.yaml --part development --episodes 120 --seed 2
# 120 closed-loop episodes (covnav scenarios generate, seed 2), start times 3.2 .. 191.0 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 172 degrees.
# Static obstacles: the 344 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 2 never-entered patches of fewer than 4 cells were left free. Predicted with the split-univ models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: univ_crossing_dev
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
  - {start: [14.75, 11.15], goal: [10.93, 9.65], time: 3.71}
  - {start: [13.16, 6.03], goal: [9.93, 1.77], time: 5}
  - {start: [8.79, 0.48], goal: [11.38, 3.87], time: 6.41}
  - {start: [14.75, 12.17], goal: [10.63, 10.53], time: 8.93}
  - {start: [4.49, 4.48], goal: [6.03, 10.95], time: 9.99}
  - {start: [4.31, 2.41], goal: [7.14, 7.27], time: 11.37}
  - {start: [12.87, 4.92], goal: [12.85, 9.69], time: 12.75}
  - {start: [0.74, 2.83], goal: [1.51, 7.13], time: 14.16}
  - {start: [8.71, 4.59], goal: [8.59, 0.53], time: 16.55}
  - {start: [12.39, 3.45], goal: [13.94, 8.46], time: 17.43}
  - {start: [12.39, 9.66], goal: [12.61, 3.42], time: 19.66}
  - {start: [5.79, 4.99], goal: [4.72, 8.95], time: 20.84}
  - {start: [6.7, 2.61], goal: [7.93, 6.9], time: 22.72}
  - {start: [12.55, 12.17], goal: [12.68, 5.7], time: 24.95}
  - {start: [11.81, 1.89], goal: [13.79, 10.93], time: 25.89}
  - {start: [7.87, 10.02], goal: [9.92, 4.26], time: 27.28}
  - {start: [11.43, 0.59], goal: [11, 6.27], time: 29.33}
  - {start: [11.38, 4.37], goal: [13.41, 7.98], time: 30.66}
  - {start: [8.05, 11.29], goal: [14.61, 11.89], time: 31.97}
  - {start: [8.49, 9.6], goal: [14.34, 12.4], time: 32.97}
  - {start: [2.74, 4.5], goal: [3.27, 12.62], time: 35.52}
  - {start: [6.98, 3.96], goal: [8.33, 9.16], time: 37.47}
  - {start: [13.53, 5.76], goal: [14.12, 11.77], time: 38.21}
  - {start: [8.22, 2.7], goal: [9.67, 9.42], time: 39.54}
  - {start: [0.58, 12.89], goal: [4.83, 4.14], time: 41.39}
  - {start: [10.95, 10.68], goal: [12.23, 4.89], time: 43.33}
  - {start: [13.72, 13.22], goal: [12.64, 5.17], time: 44.33}
  - {start: [13.41, 2.32], goal: [13.49, 11.34], time: 46.25}
  - {start: [12.32, 0.91], goal: [12.7, 5.63], time: 48.57}
  - {start: [8.19, 3.39], goal: [6.93, 8.78], time: 49.57}
  - {start: [6.57, 3.83], goal: [10.67, 12.23], time: 50.95}
  - {start: [8.09, 1.89], goal: [7.18, 6.99], time: 52.34}
  - {start: [14.03, 6.96], goal: [14.7, 11.09], time: 53.53}
  - {start: [4.79, 12.13], goal: [1.76, 5.71], time: 56.17}
  - {start: [14.73, 10.31], goal: [14.65, 2.67], time: 57.94}
  - {start: [5.69, 10.21], goal: [6.61, 5.95], time: 58.57}
  - {start: [13.58, 12.73], goal: [9.06, 12.39], time: 59.98}
  - {start: [10.92, 6.57], goal: [10.69, 1.02], time: 61.97}
  - {start: [3.12, 0.55], goal: [2.5, 6.42], time: 63.44}
  - {start: [14.87, 12.32], goal: [13.68, 5.23], time: 64.98}
  - {start: [2.22, 8.7], goal: [0.72, 4.83], time: 66.05}
  - {start: [6.93, 1.49], goal: [10.66, 5.43], time: 68.42}
  - {start: [9.43, 12.64], goal: [14.77, 13.19], time: 70.28}
  - {start: [4.59, 4.8], goal: [7.61, 12], time: 71.35}
  - {start: [10.9, 11.75], goal: [11.21, 6.47], time: 72.75}
  - {start: [3.02, 9.24], goal: [2.12, 3.47], time: 75.15}
  - {start: [5.31, 10.07], goal: [4.02, 5.87], time: 76.07}
  - {start: [14.13, 4.29], goal: [14.2, 13.07], time: 77.15}
  - {start: [14.09, 13.16], goal: [10.44, 9.82], time: 79.85}
  - {start: [9.18, 8.49], goal: [8.45, 2.04], time: 79.9}
  - {start: [2.9, 11.53], goal: [3.9, 6.07], time: 81.63}
  - {start: [8.25, 3.5], goal: [12.14, 12.71], time: 84.42}
  - {start: [3.04, 3.49], goal: [5.18, 9.91], time: 86.04}
  - {start: [9.6, 2.31], goal: [7.9, 10.72], time: 86.17}
  - {start: [6.73, 10.17], goal: [8.05, 3.84], time: 87.74}
  - {start: [8.31, 12.29], goal: [12.47, 6.04], time: 89.59}
  - {start: [10.79, 13.08], goal: [10.24, 4.21], time: 92.12}
  - {start: [11.61, 10.35], goal: [8.16, 2.74], time: 93.07}
  - {start: [8.11, 10.52], goal: [5.37, 3.01], time: 94.72}
  - {start: [14.76, 13.18], goal: [8.63, 10.82], time: 96}
  - {start: [5.95, 11.17], goal: [7.84, 6.44], time: 98.23}
  - {start: [4.95, 12.06], goal: [5.6, 5.36], time: 99.44}
  - {start: [6.75, 10.48], goal: [6.46, 5.95], time: 100.76}
  - {start: [12.51, 5.42], goal: [11.64, 10.29], time: 101.94}
  - {start: [3.14, 9.43], goal: [4.49, 4.64], time: 103.91}
  - {start: [12.32, 0.8], goal: [12.01, 8.69], time: 106.14}
  - {start: [10.7, 2.99], goal: [13.68, 6.65], time: 106.59}
  - {start: [2.61, 4.63], goal: [0.38, 8.4], time: 108.11}
  - {start: [2.82, 3.63], goal: [3.28, 8.02], time: 110.14}
  - {start: [13.52, 5.39], goal: [10.59, 12.76], time: 111.59}
  - {start: [12.73, 10.83], goal: [11.89, 4.96], time: 114.3}
  - {start: [9.6, 11.17], goal: [13.78, 13.28], time: 114.59}
  - {start: [10.59, 9.25], goal: [14.13, 13.05], time: 117.32}
  - {start: [8.67, 12.24], goal: [9.88, 4.39], time: 117.67}
  - {start: [7.95, 4.99], goal: [7.3, 11.21], time: 119.51}
  - {start: [3.95, 9.85], goal: [4.6, 3.04], time: 121.2}
  - {start: [6.38, 0.64], goal: [3.41, 10.05], time: 123.63}
  - {start: [13.06, 0.9], goal: [13.82, 5.87], time: 124.59}
  - {start: [13.85, 1.51], goal: [13.24, 6.04], time: 126.69}
  - {start: [8.73, 12.24], goal: [9.84, 6.41], time: 127.5}
  - {start: [12.21, 3.22], goal: [10.62, 10.77], time: 129.3}
  - {start: [5, 12.1], goal: [6.68, 5.89], time: 131.52}
  - {start: [10.04, 5.17], goal: [10.43, 11.91], time: 131.62}
  - {start: [5.19, 12.17], goal: [7.81, 6.69], time: 133.29}
  - {start: [9.89, 11.87], goal: [8.75, 6.61], time: 135.63}
  - {start: [0.43, 12.69], goal: [3.22, 3.81], time: 137.7}
  - {start: [3.9, 9.63], goal: [5.27, 5.78], time: 137.83}
  - {start: [12.15, 1.67], goal: [12.02, 9.33], time: 139.65}
  - {start: [9.79, 2.43], goal: [14.32, 8.52], time: 141.28}
  - {start: [5.19, 12.22], goal: [3.65, 6.03], time: 143.61}
  - {start: [8.76, 10.26], goal: [5.22, 3.96], time: 145.51}
  - {start: [9.93, 4.05], goal: [12.37, 11.81], time: 146.1}
  - {start: [8.4, 7.78], goal: [8.24, 3.21], time: 148.35}
  - {start: [6.77, 2.8], goal: [9.86, 8.23], time: 150.09}
  - {start: [8.56, 11.5], goal: [11.57, 5.03], time: 150.58}
  - {start: [13.35, 6.65], goal: [9.83, 12.6], time: 153.37}
  - {start: [4.89, 8.86], goal: [4.11, 0.81], time: 154.59}
  - {start: [7.34, 1.28], goal: [10.27, 6.95], time: 155.65}
  - {start: [5.67, 6.69], goal: [4.41, 2.82], time: 157.31}
  - {start: [10.5, 1.1], goal: [12.85, 8.12], time: 158.51}
  - {start: [11.23, 10.43], goal: [10.73, 1.97], time: 160.75}
  - {start: [6.41, 1.25], goal: [7.3, 6.88], time: 161.81}
  - {start: [8.35, 12.22], goal: [14.51, 12.29], time: 163.44}
  - {start: [0.89, 2.82], goal: [1.14, 6.9], time: 165.81}
  - {start: [7.46, 12.05], goal: [9.7, 7.32], time: 166.42}
  - {start: [7.64, 9.17], goal: [7.93, 1.03], time: 167.64}
  - {start: [3.21, 6.37], goal: [4.8, 10.19], time: 170.18}
  - {start: [8.04, 2.36], goal: [9.78, 8.9], time: 172.09}
  - {start: [7.91, 10.51], goal: [7.74, 5.92], time: 172.72}
  - {start: [12.81, 6.21], goal: [9.76, 1.48], time: 174.62}
  - {start: [10.53, 8.5], goal: [14.83, 11.48], time: 176.56}
  - {start: [12.6, 7.13], goal: [9.97, 0.56], time: 177.46}
  - {start: [7.21, 3.3], goal: [5.11, 8.28], time: 179.03}
  - {start: [11.71, 7.02], goal: [9.25, 10.69], time: 180.06}
  - {start: [9.01, 6.39], goal: [7.07, 2.51], time: 182.1}
  - {start: [3.61, 6.69], goal: [5.87, 11.05], time: 183.73}
  - {start: [8.39, 9.63], goal: [14.56, 13], time: 185}
  - {start: [12.98, 2.96], goal: [14.89, 8.28], time: 186.65}
  - {start: [9.12, 5.76], goal: [9.54, 0.68], time: 188.95}
  - {start: [9.73, 1.1], goal: [7.92, 9.87], time: 190.42}
delta: 0.05
predictor: {name: cv, model_set: univ}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: univ/test/students003.txt
