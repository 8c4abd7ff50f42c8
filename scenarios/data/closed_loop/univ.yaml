# univ_crossing: closed-loop episode set generated from univ.yaml by
#   covnav scenarios generate univ.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 3.2 .. 191.0 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 172 degrees.
# Static obstacles: the 344 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 2 never-entered patches of fewer than 4 cells were left free. Predicted with the split-univ models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: univ_crossing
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
  - {start: [5.84, 0.64], goal: [10.63, 6.8], time: 4.63}
  - {start: [4.84, 11.19], goal: [6.22, 5.74], time: 5.16}
  - {start: [9.18, 9.73], goal: [8.69, 3.82], time: 6.78}
  - {start: [10.59, 12.4], goal: [14.78, 12.68], time: 8.07}
  - {start: [14.08, 4.98], goal: [12.93, 0.98], time: 10.7}
  - {start: [10.23, 11.59], goal: [6.62, 2.83], time: 11.16}
  - {start: [10.05, 12.03], goal: [6.45, 4.34], time: 13.49}
  - {start: [14.52, 13.02], goal: [9.78, 10.28], time: 15.35}
  - {start: [11.38, 3.12], goal: [11.49, 10.55], time: 17.22}
  - {start: [14.64, 11.99], goal: [10.14, 10.15], time: 18.69}
  - {start: [5.73, 9.59], goal: [6.86, 4.88], time: 19.62}
  - {start: [14.3, 2.27], goal: [12.61, 10.18], time: 21.63}
  - {start: [11.44, 3.05], goal: [9.2, 11.02], time: 22.98}
  - {start: [7.85, 8.69], goal: [5.85, 4.95], time: 23.96}
  - {start: [8.09, 6.14], goal: [8.41, 11.37], time: 25.47}
  - {start: [4.15, 0.49], goal: [2.59, 7.03], time: 27.32}
  - {start: [14.78, 12.97], goal: [11.86, 10.22], time: 28.33}
  - {start: [7.5, 4.78], goal: [7.75, 9.82], time: 30.13}
  - {start: [7.97, 1.89], goal: [9.05, 6.11], time: 32.48}
  - {start: [8.93, 4], goal: [11.11, 7.95], time: 33.58}
  - {start: [11.59, 0.67], goal: [11.11, 6.78], time: 34.6}
  - {start: [8.77, 12.19], goal: [8.57, 7.19], time: 36.81}
  - {start: [7.96, 4.72], goal: [5.28, 11.25], time: 38.7}
  - {start: [9.3, 12.29], goal: [7.69, 3.61], time: 40.09}
  - {start: [8.14, 1.06], goal: [8.55, 10.54], time: 41.79}
  - {start: [8.19, 11.99], goal: [9.69, 3.9], time: 42.89}
  - {start: [3.54, 10.01], goal: [3.59, 3.53], time: 45.44}
  - {start: [7.49, 6.26], goal: [8.63, 10.65], time: 46.9}
  - {start: [3.7, 4.81], goal: [1.79, 8.65], time: 47.69}
  - {start: [3.28, 12.58], goal: [5.76, 5.29], time: 49.22}
  - {start: [8.65, 6.03], goal: [8.59, 10.04], time: 51.32}
  - {start: [6.34, 1.44], goal: [7.68, 6.85], time: 51.92}
  - {start: [11.12, 11.52], goal: [11.99, 7.16], time: 53.92}
  - {start: [13.41, 4.43], goal: [11.43, 0.8], time: 55.09}
  - {start: [7.32, 1.45], goal: [7.53, 6.62], time: 57.72}
  - {start: [13.81, 4.65], goal: [14.89, 10.09], time: 57.99}
  - {start: [4.67, 0.37], goal: [5.24, 6.42], time: 60.94}
  - {start: [12.28, 4.8], goal: [13.91, 8.95], time: 61.6}
  - {start: [10.37, 0.92], goal: [11.43, 5.14], time: 62.81}
  - {start: [11.68, 11.12], goal: [12.18, 7.13], time: 65.32}
  - {start: [4.89, 12.03], goal: [7.65, 6.02], time: 66.64}
  - {start: [11.49, 12.68], goal: [13.35, 4.14], time: 68.19}
  - {start: [9.62, 7.91], goal: [8.46, 3.29], time: 70.12}
  - {start: [2.48, 3.3], goal: [2.79, 7.88], time: 71.78}
  - {start: [6.79, 10.34], goal: [6.88, 6.21], time: 73.05}
  - {start: [9.69, 12.61], goal: [9.72, 7.29], time: 74.39}
  - {start: [8.59, 10.93], goal: [8.42, 3.65], time: 75.9}
  - {start: [9.53, 12.78], goal: [11.35, 4.96], time: 76.99}
  - {start: [5.12, 1.8], goal: [4.3, 9.93], time: 79.38}
  - {start: [10.38, 7.57], goal: [9.89, 3.01], time: 80.86}
  - {start: [6.92, 10.7], goal: [9.69, 5.14], time: 81.59}
  - {start: [14.89, 11.83], goal: [10.85, 11.78], time: 83.12}
  - {start: [4.95, 4.93], goal: [6.37, 10.94], time: 85.26}
  - {start: [9.51, 12.58], goal: [8.83, 5.78], time: 86.38}
  - {start: [4.28, 11.95], goal: [7.81, 2.83], time: 88.91}
  - {start: [9.1, 1.03], goal: [7.77, 8.6], time: 89.6}
  - {start: [12.73, 10.56], goal: [11.64, 6.24], time: 91.83}
  - {start: [4.06, 3.88], goal: [7.16, 10.56], time: 93.7}
  - {start: [8.6, 0.57], goal: [10.73, 8.16], time: 94.46}
  - {start: [10.89, 11.23], goal: [10.83, 4.66], time: 96.06}
  - {start: [8.24, 10.53], goal: [8.64, 5.75], time: 98.44}
  - {start: [14.55, 11.76], goal: [9.21, 10.11], time: 98.86}
  - {start: [6.25, 4.14], goal: [5.83, 8.68], time: 101.23}
  - {start: [10.48, 2.91], goal: [12.48, 7.4], time: 101.92}
  - {start: [12.79, 1.05], goal: [14.55, 7.3], time: 103.95}
  - {start: [14.04, 11.62], goal: [10.8, 5.17], time: 105.75}
  - {start: [10.61, 2.65], goal: [13.75, 6.97], time: 106.7}
  - {start: [13.24, 10.76], goal: [11.67, 6.06], time: 108.57}
  - {start: [13.37, 5.61], goal: [11.62, 11.24], time: 110.14}
  - {start: [8, 10.89], goal: [7.13, 6.16], time: 112.02}
  - {start: [7.7, 4.48], goal: [7.09, 11.3], time: 113.54}
  - {start: [4.74, 5.9], goal: [4.98, 1.8], time: 115.33}
  - {start: [13.34, 4.19], goal: [11.38, 11.62], time: 116.48}
  - {start: [9.13, 6.35], goal: [5.81, 0.55], time: 118.4}
  - {start: [6.43, 2.83], goal: [4.13, 12.05], time: 119.35}
  - {start: [10.31, 10.71], goal: [9.45, 2.31], time: 121.05}
  - {start: [13.47, 0.96], goal: [14.32, 7.5], time: 123.64}
  - {start: [5.23, 12.27], goal: [3.86, 8.23], time: 123.86}
  - {start: [13.07, 1.01], goal: [13.83, 6.31], time: 126.35}
  - {start: [11.65, 11.13], goal: [13.49, 4.76], time: 128.13}
  - {start: [1.85, 3.47], goal: [2.59, 8.38], time: 129.7}
  - {start: [2.51, 3.43], goal: [3.3, 7.4], time: 130.49}
  - {start: [10.92, 11.49], goal: [10.47, 6.42], time: 132.65}
  - {start: [1.9, 3.49], goal: [3.43, 8.29], time: 133.77}
  - {start: [1.38, 3.41], goal: [2.3, 8.74], time: 135.32}
  - {start: [7.51, 11.18], goal: [8.11, 4.68], time: 137.13}
  - {start: [6.09, 11.29], goal: [6.73, 7.09], time: 139.19}
  - {start: [2.85, 3.58], goal: [4.42, 9.8], time: 139.4}
  - {start: [6, 5.72], goal: [5.51, 11.46], time: 141.23}
  - {start: [5.03, 12.22], goal: [2.68, 5.51], time: 142.73}
  - {start: [10.72, 2.01], goal: [14.75, 7.73], time: 145.14}
  - {start: [13.69, 13.23], goal: [10.8, 8.43], time: 146.06}
  - {start: [6.77, 1.72], goal: [9.91, 9.18], time: 147.22}
  - {start: [11.15, 12.68], goal: [11.41, 4.45], time: 148.89}
  - {start: [3.91, 10.15], goal: [5.65, 4.74], time: 150.71}
  - {start: [5.87, 10.3], goal: [6.04, 5.13], time: 152.62}
  - {start: [7, 4.54], goal: [9.2, 10.25], time: 153.76}
  - {start: [8.68, 12.08], goal: [5.69, 4.48], time: 155.11}
  - {start: [10.38, 11.48], goal: [6.57, 2.62], time: 156.6}
  - {start: [5.08, 0.98], goal: [1.69, 8.45], time: 158.72}
  - {start: [8.05, 11.21], goal: [6.8, 3.03], time: 159.95}
  - {start: [10.92, 0.94], goal: [11.25, 6.92], time: 162.28}
  - {start: [6.74, 1.25], goal: [5.06, 7.92], time: 163.01}
  - {start: [9.86, 0.49], goal: [9.72, 7.19], time: 164.85}
  - {start: [9.52, 12.01], goal: [11.32, 5.01], time: 166.87}
  - {start: [14.65, 13.13], goal: [8.94, 12.11], time: 168.14}
  - {start: [7.23, 11.54], goal: [9.9, 4.97], time: 170.64}
  - {start: [10.7, 2.07], goal: [9.67, 8.93], time: 170.87}
  - {start: [12.63, 5.83], goal: [10.99, 13.3], time: 173.16}
  - {start: [9.09, 2.63], goal: [12.1, 5.87], time: 174.43}
  - {start: [11.93, 8.54], goal: [10.14, 3.23], time: 176.71}
  - {start: [6.99, 11.44], goal: [3.22, 4.84], time: 178.48}
  - {start: [8.94, 4.17], goal: [10.35, 8.09], time: 180.03}
  - {start: [8.09, 3.2], goal: [7.91, 10.44], time: 181.47}
  - {start: [9.23, 0.34], goal: [10.58, 8.8], time: 182.99}
  - {start: [9.67, 10.85], goal: [8.1, 5.5], time: 184.25}
  - {start: [4.01, 10.74], goal: [5.14, 5.77], time: 186.13}
  - {start: [10.21, 3.05], goal: [7.15, 10], time: 186.91}
  - {start: [5.37, 10.14], goal: [4.56, 3.59], time: 189.03}
  - {start: [1.32, 8.24], goal: [4.29, 0.59], time: 190.73}
delta: 0.05
predictor: {name: cv, model_set: univ}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: univ/test/students003.txt
