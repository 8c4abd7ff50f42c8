# zara1_crossing: closed-loop episode set generated from zara1.yaml by
#   covnav scenarios generate zara1.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 3.2 .. 335.4 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 178 degrees.
# Static obstacles: the 550 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara1 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara1_crossing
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
  - {start: [3.25, 7.43], goal: [4.41, 2.82], time: 3.45}
  - {start: [12.76, 7.48], goal: [11.84, 0.54], time: 8.24}
  - {start: [11.84, 2.02], goal: [12.77, 6.01], time: 10.93}
  - {start: [12.3, 2.21], goal: [12.28, 9.48], time: 12.76}
  - {start: [11.15, 0.42], goal: [14.45, 6.47], time: 16.05}
  - {start: [5.43, 2.5], goal: [5.16, 7.1], time: 17.7}
  - {start: [4.2, 7.27], goal: [4.21, 2.69], time: 21.53}
  - {start: [3.68, 7.5], goal: [0.89, 2.7], time: 22.77}
  - {start: [2.12, 2.72], goal: [0.53, 8.1], time: 25.92}
  - {start: [1.38, 2.14], goal: [1.43, 6.97], time: 28.29}
  - {start: [9.78, 0.71], goal: [13.83, 9.28], time: 32.45}
  - {start: [11.8, 6.5], goal: [12.01, 2.32], time: 34.97}
  - {start: [9.73, 2.88], goal: [12.07, 8.54], time: 36.98}
  - {start: [10.57, 0.67], goal: [12.43, 4.67], time: 40.76}
  - {start: [11.44, 5.23], goal: [9.48, 0.24], time: 42.15}
  - {start: [6.28, 6.43], goal: [4.6, 2.63], time: 44.78}
  - {start: [12.22, 9.01], goal: [14.9, 4.12], time: 47.82}
  - {start: [10.05, 3.44], goal: [12.13, 8.61], time: 52.17}
  - {start: [0.78, 7.63], goal: [0.48, 2.13], time: 55.33}
  - {start: [1.58, 2.41], goal: [0.71, 7.34], time: 57.45}
  - {start: [6.82, 7.05], goal: [5.68, 2.51], time: 60.51}
  - {start: [9.57, 1.89], goal: [10.62, 5.93], time: 62.09}
  - {start: [8.74, 6.6], goal: [6.72, 3.03], time: 66.39}
  - {start: [11.93, 8.44], goal: [9.99, 2.02], time: 68.12}
  - {start: [6.45, 7.25], goal: [5.02, 2.84], time: 70.2}
  - {start: [1.28, 3.25], goal: [1.65, 7.42], time: 73.53}
  - {start: [1.39, 3.28], goal: [2.99, 7.45], time: 76.69}
  - {start: [1.71, 6.76], goal: [3.37, 2.76], time: 80.45}
  - {start: [13.66, 6.9], goal: [13.22, 2.63], time: 81.38}
  - {start: [12.3, 1.5], goal: [14.18, 6.6], time: 84.38}
  - {start: [10.86, 2.07], goal: [12.76, 5.93], time: 86.33}
  - {start: [13.86, 6.1], goal: [12.24, 1.87], time: 91.74}
  - {start: [12.99, 2.15], goal: [13.65, 7.35], time: 93.5}
  - {start: [11.49, 1.7], goal: [14.36, 7.66], time: 97.15}
  - {start: [14.95, 2.84], goal: [12.48, 7.51], time: 98.31}
  - {start: [14.15, 2.84], goal: [13.28, 7.51], time: 100.91}
  - {start: [7.37, 2.64], goal: [7.78, 7.06], time: 105.29}
  - {start: [0.63, 6.57], goal: [2.38, 2.74], time: 107.69}
  - {start: [2.5, 6.57], goal: [0.5, 2.74], time: 109.05}
  - {start: [10.55, 1.16], goal: [12.72, 7.4], time: 111.55}
  - {start: [10.81, 1.81], goal: [12.74, 7.85], time: 113.94}
  - {start: [3.71, 2.75], goal: [1.89, 6.61], time: 118.09}
  - {start: [6.83, 3.15], goal: [6.54, 7.3], time: 121.71}
  - {start: [7.91, 6.87], goal: [6.63, 1.24], time: 124.93}
  - {start: [8.9, 1.15], goal: [10.91, 4.85], time: 125.77}
  - {start: [10.53, 5.97], goal: [9.44, 0.62], time: 128.51}
  - {start: [10.65, 1.79], goal: [8.9, 6.17], time: 130.95}
  - {start: [10.96, 5.9], goal: [10.57, 0.69], time: 133.08}
  - {start: [11.12, 4.77], goal: [11.75, 0.68], time: 134.63}
  - {start: [10.48, 5.98], goal: [11.21, 1.05], time: 136.27}
  - {start: [13.54, 6.18], goal: [12.49, 1.62], time: 140.8}
  - {start: [14.83, 7.2], goal: [14.12, 2.66], time: 143.58}
  - {start: [12.13, 8.28], goal: [12.72, 1.97], time: 144.8}
  - {start: [2.24, 2.63], goal: [3.98, 6.53], time: 147.41}
  - {start: [12.86, 6.76], goal: [14.05, 2.68], time: 151.46}
  - {start: [2.5, 2.6], goal: [2.72, 7.15], time: 154.1}
  - {start: [12.03, 6.52], goal: [10.92, 1.04], time: 158.21}
  - {start: [12.33, 6.92], goal: [12.98, 2.26], time: 158.79}
  - {start: [11.9, 8.43], goal: [12.76, 4.33], time: 163.22}
  - {start: [12.98, 10.7], goal: [10.52, 1.52], time: 165.68}
  - {start: [12.98, 3.45], goal: [12.97, 9.21], time: 169.17}
  - {start: [7.2, 0.22], goal: [7.43, 5.78], time: 171.99}
  - {start: [7.08, 0.21], goal: [7.54, 5.79], time: 174.11}
  - {start: [13.42, 6.09], goal: [10.95, 0.15], time: 176.79}
  - {start: [9.91, 6.51], goal: [11.76, 1.8], time: 178.02}
  - {start: [11.48, 6.18], goal: [10.19, 2.14], time: 182.35}
  - {start: [11.53, 2.76], goal: [12.14, 6.73], time: 184.64}
  - {start: [13.78, 10.19], goal: [11.32, 1.9], time: 186.23}
  - {start: [9.94, 6.41], goal: [12.04, 1.71], time: 190.22}
  - {start: [3.03, 2.81], goal: [1.38, 7.01], time: 193.06}
  - {start: [1.56, 7.22], goal: [2.86, 2.6], time: 195.41}
  - {start: [12.73, 2.37], goal: [13.62, 7.87], time: 199.71}
  - {start: [2.07, 3.75], goal: [1.08, 7.83], time: 200.94}
  - {start: [11.97, 9.13], goal: [13.91, 3.66], time: 204.95}
  - {start: [9.25, 1.21], goal: [9.09, 6.58], time: 207.07}
  - {start: [9.26, 0.34], goal: [10.13, 5.47], time: 209.34}
  - {start: [1.24, 2.24], goal: [4.17, 7.34], time: 212.32}
  - {start: [1.04, 2.02], goal: [0.94, 6.79], time: 214.21}
  - {start: [8.68, 0.26], goal: [8.81, 6.39], time: 216.48}
  - {start: [6.02, 6.62], goal: [5.11, 2.61], time: 221.26}
  - {start: [3.91, 7.34], goal: [1.48, 2.51], time: 222.7}
  - {start: [11.86, 0.77], goal: [10.57, 4.9], time: 225.71}
  - {start: [7.39, 0.57], goal: [7.13, 5.29], time: 228.49}
  - {start: [12.9, 6.77], goal: [10.56, 0.73], time: 231.72}
  - {start: [5.48, 6.63], goal: [3.33, 2.6], time: 234.53}
  - {start: [9.86, 0.71], goal: [7.83, 6.62], time: 237.25}
  - {start: [5.16, 7.59], goal: [3.33, 3.54], time: 239.59}
  - {start: [9.44, 0.89], goal: [11.15, 5.89], time: 241.96}
  - {start: [7.23, 2.94], goal: [7.07, 7.02], time: 246.24}
  - {start: [0.92, 2.71], goal: [1.83, 7.14], time: 249.58}
  - {start: [8.62, 5.3], goal: [8.84, 0.15], time: 251.17}
  - {start: [11.24, 0.35], goal: [9.64, 5.19], time: 253.22}
  - {start: [12.31, 2.45], goal: [13.23, 9], time: 257.58}
  - {start: [11.67, 1.12], goal: [9.58, 6.33], time: 260.14}
  - {start: [8.29, 6.93], goal: [6.39, 2.67], time: 262.66}
  - {start: [10.52, 2.35], goal: [9.67, 6.51], time: 265.33}
  - {start: [2.61, 7.44], goal: [0.4, 3.42], time: 267.74}
  - {start: [9.62, 0.58], goal: [7.62, 4.77], time: 270.76}
  - {start: [6.39, 6.54], goal: [7.19, 0.43], time: 272.98}
  - {start: [9.43, 0.56], goal: [9.29, 6.52], time: 275.57}
  - {start: [6.13, 1.94], goal: [7.28, 6.17], time: 278.81}
  - {start: [5.28, 7.32], goal: [5.91, 2.25], time: 280.12}
  - {start: [12.49, 8.12], goal: [11.16, 0.39], time: 285.23}
  - {start: [13.48, 2.79], goal: [13.85, 6.84], time: 287.86}
  - {start: [9.93, 5.55], goal: [11.75, 0.68], time: 290.46}
  - {start: [9.42, 4.91], goal: [9.83, 0.69], time: 292.36}
  - {start: [8.5, 0.17], goal: [6.5, 5.14], time: 294.81}
  - {start: [6.69, 7.08], goal: [5.9, 2.26], time: 297.34}
  - {start: [3.88, 6.67], goal: [2.17, 2.66], time: 299.61}
  - {start: [0.6, 3], goal: [0.96, 7.11], time: 302.9}
  - {start: [13.25, 8.22], goal: [10.16, 0.75], time: 307.22}
  - {start: [5.18, 7.44], goal: [4.98, 2.83], time: 309.93}
  - {start: [6.23, 2.56], goal: [4.8, 7.55], time: 310.91}
  - {start: [9.32, 6.55], goal: [10.58, 2.12], time: 315.31}
  - {start: [9.5, 6.08], goal: [11.26, 0.27], time: 316.48}
  - {start: [10.94, 0.43], goal: [6.77, 0.88], time: 320.46}
  - {start: [11.67, 1.29], goal: [10.84, 6.05], time: 322.29}
  - {start: [13.95, 5.48], goal: [11.96, 1.54], time: 324.58}
  - {start: [9.54, 1.37], goal: [13.69, 10.3], time: 331.96}
  - {start: [10.9, 1.67], goal: [12.33, 10], time: 335.28}
delta: 0.05
predictor: {name: cv, model_set: zara1}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: zara1/test/crowds_zara01.txt
