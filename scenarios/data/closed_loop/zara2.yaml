# zara2_crossing: closed-loop episode set generated from zara2.yaml by
#   covnav scenarios generate zara2.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 3.6 .. 395.8 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 178 degrees.
# Static obstacles: the 554 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 1 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara2 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara2_crossing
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
  - {start: [8.07, 7.39], goal: [7.55, 1.3], time: 4.04}
  - {start: [4.7, 4.48], goal: [3.44, 8.55], time: 7.16}
  - {start: [3.6, 8.21], goal: [3.89, 4.13], time: 12.74}
  - {start: [2.91, 4.31], goal: [4.58, 8.03], time: 14.88}
  - {start: [9.22, 2.52], goal: [13.56, 9.82], time: 18.56}
  - {start: [13.32, 7.51], goal: [10.27, 1.82], time: 20.82}
  - {start: [9.71, 0.52], goal: [7.34, 8.59], time: 23.42}
  - {start: [6.96, 4.62], goal: [7.12, 8.62], time: 27.81}
  - {start: [9.52, 8.71], goal: [7.47, 4.43], time: 31.59}
  - {start: [0.22, 0.7], goal: [0.41, 9.64], time: 35.49}
  - {start: [1.17, 8.15], goal: [1.95, 2.35], time: 36.77}
  - {start: [0.17, 8.58], goal: [1.78, 2.16], time: 41.76}
  - {start: [3.03, 7.92], goal: [3.6, 3.81], time: 43.6}
  - {start: [9.23, 1.07], goal: [8.98, 6.16], time: 48.12}
  - {start: [12.77, 10.75], goal: [11.62, 5.44], time: 51.19}
  - {start: [7.39, 0.26], goal: [6.27, 7.12], time: 52.78}
  - {start: [11.17, 7.62], goal: [7.87, 2.4], time: 56.12}
  - {start: [0.51, 9.79], goal: [1.74, 5.64], time: 59.75}
  - {start: [13.08, 10.37], goal: [10.08, 4.34], time: 63.03}
  - {start: [0.57, 5.23], goal: [0.82, 9.38], time: 66.96}
  - {start: [0.16, 9.47], goal: [1.42, 4.87], time: 71.82}
  - {start: [6.98, 7.05], goal: [8.16, 0.52], time: 75.35}
  - {start: [8.67, 0.46], goal: [6.2, 8.58], time: 78.29}
  - {start: [7.32, 1.5], goal: [7.62, 6.63], time: 81.21}
  - {start: [12.63, 9.89], goal: [14.68, 4.36], time: 83.12}
  - {start: [7.85, 4.56], goal: [9.25, 8.66], time: 87.06}
  - {start: [14.47, 3.48], goal: [14.34, 7.97], time: 90.23}
  - {start: [11.49, 7.51], goal: [12.34, 3.57], time: 92.9}
  - {start: [1.37, 1.59], goal: [4.26, 8.56], time: 97.58}
  - {start: [1.64, 8.67], goal: [1.29, 4.62], time: 99.41}
  - {start: [1.42, 0.58], goal: [2.78, 6.44], time: 103.63}
  - {start: [1.43, 0.81], goal: [2.25, 6.18], time: 105.4}
  - {start: [14.16, 5.54], goal: [13.82, 10.5], time: 110.9}
  - {start: [11.18, 3.09], goal: [13.82, 12.21], time: 112.87}
  - {start: [0.54, 4.65], goal: [1.02, 9.09], time: 116.49}
  - {start: [9.59, 8.93], goal: [9.5, 4.65], time: 119.88}
  - {start: [8.03, 2.42], goal: [8.91, 8.62], time: 123.76}
  - {start: [10.26, 7.67], goal: [8.39, 3.4], time: 125.03}
  - {start: [7.28, 4.46], goal: [6.29, 8.92], time: 129.33}
  - {start: [8.97, 8.6], goal: [11.4, 2.87], time: 132}
  - {start: [11.38, 0.77], goal: [14.87, 9.01], time: 135.35}
  - {start: [11.9, 2.67], goal: [13.99, 9.65], time: 137.69}
  - {start: [1.97, 2.13], goal: [1.6, 6.47], time: 142.49}
  - {start: [0.9, 3.1], goal: [2.55, 8.55], time: 146.43}
  - {start: [1.58, 8.32], goal: [3.56, 3.72], time: 147.79}
  - {start: [2.48, 3.64], goal: [1.81, 8.2], time: 151.12}
  - {start: [9.95, 2.79], goal: [9.35, 8.85], time: 156.51}
  - {start: [8.77, 8.62], goal: [8.26, 4.05], time: 159.89}
  - {start: [7.1, 8.66], goal: [5.37, 3.74], time: 161.77}
  - {start: [6.51, 4.13], goal: [4.91, 8.57], time: 165.35}
  - {start: [3.56, 6.54], goal: [5.14, 1.74], time: 167.47}
  - {start: [11.27, 7.29], goal: [11.58, 2.28], time: 172.24}
  - {start: [13, 8.33], goal: [9.16, 1.77], time: 176.81}
  - {start: [10.58, 7.51], goal: [8.18, 2.53], time: 180.05}
  - {start: [10.66, 2.21], goal: [12.42, 6.37], time: 182.34}
  - {start: [5.17, 1.78], goal: [3.7, 6.66], time: 186.27}
  - {start: [0.74, 2.71], goal: [0.64, 9.52], time: 189.34}
  - {start: [6.14, 8.85], goal: [5.48, 2.28], time: 192.32}
  - {start: [6.94, 2.43], goal: [4.61, 8.65], time: 195.86}
  - {start: [4.99, 8.61], goal: [6.51, 3.88], time: 196.61}
  - {start: [8.46, 2.73], goal: [7.6, 7.93], time: 201.34}
  - {start: [4.97, 8.46], goal: [6.48, 2.69], time: 206.23}
  - {start: [5.19, 8.55], goal: [6.19, 3.94], time: 209.25}
  - {start: [8.66, 0.73], goal: [6.85, 8.58], time: 212.19}
  - {start: [6.84, 3.34], goal: [5.97, 8.83], time: 214.73}
  - {start: [13.56, 11.47], goal: [14.87, 2.73], time: 217.9}
  - {start: [5.75, 8.25], goal: [5.57, 4.22], time: 219.72}
  - {start: [3.82, 7.56], goal: [1.57, 1.81], time: 225.65}
  - {start: [8.78, 8.5], goal: [4.44, 0.63], time: 229.02}
  - {start: [0.14, 0.62], goal: [2.96, 8.15], time: 231.05}
  - {start: [5.92, 2.18], goal: [6.35, 6.35], time: 232.53}
  - {start: [5.9, 1.57], goal: [6.44, 6.99], time: 236.23}
  - {start: [6.68, 0.23], goal: [6.92, 8.1], time: 240.24}
  - {start: [7.27, 6.12], goal: [6.33, 2.22], time: 242.88}
  - {start: [6.91, 6.65], goal: [5.42, 1.92], time: 247.25}
  - {start: [3.73, 8.63], goal: [3.37, 3.93], time: 249.9}
  - {start: [7.96, 8.48], goal: [6.62, 3.58], time: 254.47}
  - {start: [7.19, 7.83], goal: [6.54, 0.58], time: 256.05}
  - {start: [4.28, 0.79], goal: [7.99, 7.81], time: 258.77}
  - {start: [5.48, 1.7], goal: [8.28, 6.73], time: 264.16}
  - {start: [1.55, 5.21], goal: [0.51, 9.8], time: 265.93}
  - {start: [6.95, 2.93], goal: [6.27, 6.97], time: 269.48}
  - {start: [5.95, 1.52], goal: [6.18, 8.38], time: 274.34}
  - {start: [8.91, 4.31], goal: [7.32, 8.51], time: 277.67}
  - {start: [8.07, 2.94], goal: [6.9, 8.69], time: 280}
  - {start: [0.94, 2.39], goal: [0.43, 6.55], time: 282.34}
  - {start: [6.18, 7.02], goal: [7.6, 1.42], time: 287.01}
  - {start: [5.8, 1.57], goal: [7.96, 6.88], time: 290.7}
  - {start: [7.02, 1.21], goal: [6.03, 8.81], time: 294.26}
  - {start: [6.52, 8.71], goal: [7.62, 4.63], time: 295.36}
  - {start: [5.75, 1.79], goal: [8.01, 6.66], time: 300.81}
  - {start: [7.38, 6.45], goal: [6.37, 2], time: 301.12}
  - {start: [11.95, 3.2], goal: [14.56, 9.9], time: 307.24}
  - {start: [0.54, 7.42], goal: [0.83, 2.5], time: 310.42}
  - {start: [6.13, 9], goal: [7.98, 4.14], time: 313.26}
  - {start: [3.26, 8.34], goal: [4.97, 2.91], time: 316.29}
  - {start: [5.04, 1.61], goal: [7.03, 7.07], time: 318.8}
  - {start: [14.12, 7.26], goal: [11.91, 3.54], time: 321.4}
  - {start: [1.4, 7.45], goal: [0.13, 1.24], time: 323.9}
  - {start: [7.45, 1.54], goal: [5.48, 8.48], time: 330.43}
  - {start: [8.97, 8.25], goal: [11.41, 2.59], time: 331.08}
  - {start: [7.13, 8.31], goal: [5.79, 1.71], time: 334.57}
  - {start: [13.28, 7.84], goal: [13.21, 3.7], time: 339.57}
  - {start: [5.05, 3.13], goal: [7.01, 7.21], time: 343.18}
  - {start: [4.6, 1.65], goal: [8.3, 8.37], time: 345.29}
  - {start: [7.38, 1.59], goal: [5.5, 8.44], time: 348.27}
  - {start: [7.15, 8.68], goal: [5.81, 2.67], time: 350.49}
  - {start: [6.33, 0.87], goal: [7.34, 7.57], time: 354.94}
  - {start: [6.81, 1.91], goal: [5.2, 8.43], time: 357.08}
  - {start: [5.86, 1.83], goal: [7.8, 6.62], time: 361.4}
  - {start: [7.08, 0.35], goal: [4.89, 8.34], time: 365.07}
  - {start: [6.7, 7.69], goal: [6.13, 2.33], time: 368.96}
  - {start: [7.01, 7.84], goal: [5.81, 2.19], time: 371.96}
  - {start: [12.46, 3.95], goal: [12.78, 8.49], time: 374.28}
  - {start: [12.76, 9.22], goal: [12.01, 2.6], time: 377.97}
  - {start: [9.54, 9.01], goal: [7.54, 5.2], time: 379.78}
  - {start: [10.82, 1], goal: [9.95, 7.79], time: 383.57}
  - {start: [7.18, 7.57], goal: [5.79, 1.61], time: 388.51}
  - {start: [2.12, 8.14], goal: [4.7, 3.73], time: 391.8}
  - {start: [7.4, 8.05], goal: [8.97, 3.21], time: 394.58}
delta: 0.05
predictor: {name: cv, model_set: zara2}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara2/test/crowds_zara02.txt
