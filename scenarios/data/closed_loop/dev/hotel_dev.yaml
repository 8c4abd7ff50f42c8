# hotel_crossing_dev: closed-loop episode set generated from hotel.yaml by
#   covnav scenarios generate hotel.yaml --part development --episodes 120 --seed 2
# 120 closed-loop episodes (covnav scenarios generate, seed 2), start times 3.2 .. 697.4 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 91 degrees.
# Static obstacles: the 179 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-hotel models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: hotel_crossing_dev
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
  - {start: [3.03, 3.34], goal: [-1.89, 1.66], time: 6.98}
  - {start: [-2.37, -6.04], goal: [3.79, -5.7], time: 8.34}
  - {start: [-1.16, -0.82], goal: [3.6, -0.6], time: 12.38}
  - {start: [-1.02, -1.24], goal: [3.6, 1.12], time: 14.06}
  - {start: [-2.6, 0.75], goal: [2.7, 2.91], time: 15.46}
  - {start: [-1.2, -0.96], goal: [3.78, -1.98], time: 18.34}
  - {start: [-1.37, 0.11], goal: [3.63, -1.53], time: 20.85}
  - {start: [3.54, -4.59], goal: [-1.6, -7.15], time: 27.28}
  - {start: [2.7, -5.91], goal: [-1.56, -6.59], time: 34.12}
  - {start: [3.73, -6.41], goal: [-0.09, -5.07], time: 43.37}
  - {start: [-2.16, -8.96], goal: [3.7, -8.32], time: 48.6}
  - {start: [3.74, -6.35], goal: [-0.48, -5.21], time: 49.51}
  - {start: [3.38, 1.1], goal: [-2.14, 0], time: 58.26}
  - {start: [3.74, -0.29], goal: [-0.24, 1.61], time: 65.16}
  - {start: [2.93, 3.65], goal: [-0.93, 2.43], time: 72.21}
  - {start: [3.54, -2.11], goal: [-1.32, 0.07], time: 77.44}
  - {start: [-1.81, -2.81], goal: [2.95, -0.95], time: 80.21}
  - {start: [0.08, -3.02], goal: [3.68, -1.06], time: 87.33}
  - {start: [-0.12, 1.23], goal: [3.7, -0.13], time: 106.45}
  - {start: [3.58, -2.88], goal: [-0.38, -2.2], time: 111.19}
  - {start: [3.71, -0.56], goal: [-0.13, -1.98], time: 111.86}
  - {start: [-1.09, -5.42], goal: [3.07, -7.42], time: 115.98}
  - {start: [3.36, -9.39], goal: [-1.96, -9.17], time: 117.59}
  - {start: [3.72, 0.4], goal: [-0.3, 1.42], time: 122.59}
  - {start: [3.54, -8.4], goal: [-1.1, -8.08], time: 125.61}
  - {start: [3.75, -0.54], goal: [-1.09, -1.78], time: 131.16}
  - {start: [-1.02, -8.03], goal: [3.54, -8.47], time: 134.24}
  - {start: [-1.05, -7.91], goal: [3.53, -8.53], time: 137.57}
  - {start: [-1.11, -8.07], goal: [3.61, -8.19], time: 156.42}
  - {start: [-0.79, 2.28], goal: [3.45, 2.86], time: 157.91}
  - {start: [3.6, -4.78], goal: [-0.94, -4.16], time: 164.53}
  - {start: [-0.91, -7.3], goal: [3.65, -9.24], time: 170.26}
  - {start: [-0.85, -7.44], goal: [3.59, -9.1], time: 175.45}
  - {start: [3.65, -8.67], goal: [-0.91, -7.87], time: 181.92}
  - {start: [3.58, -9.4], goal: [-0.84, -7.14], time: 184.49}
  - {start: [3.39, -8.63], goal: [-0.65, -7.91], time: 185.63}
  - {start: [0.05, 0.58], goal: [3.71, 2.36], time: 193.54}
  - {start: [3.68, 1.73], goal: [-0.08, 3.63], time: 198.25}
  - {start: [-0.55, -2.78], goal: [3.59, -4.74], time: 204.28}
  - {start: [-1.12, -0.54], goal: [3.78, -1.52], time: 208.64}
  - {start: [3.64, -0.81], goal: [-1, 1.59], time: 213.12}
  - {start: [3.38, -0.76], goal: [-2.1, 0.88], time: 222.8}
  - {start: [-0.87, -7.55], goal: [3.55, -9.21], time: 228.33}
  - {start: [-0.82, -1.7], goal: [3.76, -2.02], time: 229.03}
  - {start: [3.78, -4.5], goal: [-0.98, -5.58], time: 229.67}
  - {start: [-0.87, -8.01], goal: [3.71, -8.59], time: 234.6}
  - {start: [3.68, 0.14], goal: [-0.5, -0.66], time: 250.59}
  - {start: [-0.95, 0.33], goal: [3.57, 0.15], time: 254.31}
  - {start: [-2.32, 0.41], goal: [2.14, 0.71], time: 263.4}
  - {start: [2.86, 2.04], goal: [-2.46, 0.52], time: 265.72}
  - {start: [-2.44, -5.63], goal: [2.46, -8.23], time: 272.72}
  - {start: [-2.61, -7.73], goal: [2.13, -6.09], time: 278.36}
  - {start: [-0.67, 3.63], goal: [3.63, 2.57], time: 281.06}
  - {start: [-2.6, -7.28], goal: [2.12, -6.54], time: 287.94}
  - {start: [3.72, -7.07], goal: [-1.04, -7.79], time: 293.79}
  - {start: [3.61, -4.83], goal: [-0.67, -7.11], time: 296.44}
  - {start: [3.62, -0.02], goal: [-1.08, -2.32], time: 299.75}
  - {start: [-2.62, 1.43], goal: [2.62, 3.21], time: 305.72}
  - {start: [3.71, 0.1], goal: [-1.47, 0.56], time: 317.9}
  - {start: [-1.32, -3.54], goal: [3.64, -2.64], time: 323.07}
  - {start: [-2.55, -2.98], goal: [1.71, -4.46], time: 367.63}
  - {start: [-0.81, -7.96], goal: [3.59, -9.34], time: 369.73}
  - {start: [3.04, -5.74], goal: [-1.5, -3.48], time: 373}
  - {start: [-1.54, -2.42], goal: [2.7, -4.56], time: 375.03}
  - {start: [-2.57, -3.06], goal: [2.51, -5.48], time: 382.08}
  - {start: [-0.19, 3.21], goal: [3.59, 1.57], time: 389.36}
  - {start: [3.54, -0.7], goal: [-2.16, -2.38], time: 396.03}
  - {start: [3.64, -2.81], goal: [-1.32, -4.85], time: 396.98}
  - {start: [-1.66, -4.46], goal: [3.58, -1.74], time: 399.15}
  - {start: [-1.13, -4.08], goal: [3.63, -6.02], time: 403.88}
  - {start: [-1.12, -7.86], goal: [3.7, -7.06], time: 409.36}
  - {start: [3.74, 2.79], goal: [-0.28, 3.63], time: 418.4}
  - {start: [3.72, 1.34], goal: [-0.9, 0.02], time: 423.96}
  - {start: [-2.48, -3.42], goal: [3.08, -2.36], time: 428.26}
  - {start: [3.78, -7.97], goal: [-1.3, -7.19], time: 434.91}
  - {start: [-0.51, -6.21], goal: [3.59, -4.95], time: 441.72}
  - {start: [3.79, -1.94], goal: [-0.57, -3.34], time: 445.99}
  - {start: [3.52, -0.23], goal: [-1.92, -1.23], time: 450.33}
  - {start: [-1.94, -4.03], goal: [3.2, -5.51], time: 456.07}
  - {start: [-0.51, -3.81], goal: [3.59, -3.01], time: 465.88}
  - {start: [3.61, -6.3], goal: [-0.81, -5], time: 467.06}
  - {start: [3.71, -7.95], goal: [-0.95, -6.81], time: 472.87}
  - {start: [3.58, 2.29], goal: [-1.54, -0.25], time: 493.22}
  - {start: [-0.48, -3.3], goal: [3.44, -1.68], time: 493.54}
  - {start: [-2.27, 0.72], goal: [2.21, 1.56], time: 498.1}
  - {start: [-0.36, -0.82], goal: [3.76, -0.36], time: 502.49}
  - {start: [-1.84, -6.16], goal: [3.54, -6.5], time: 508.29}
  - {start: [2.81, 0.38], goal: [-2.05, -0.86], time: 514.33}
  - {start: [-0.16, -7.13], goal: [3.66, -8.95], time: 523.26}
  - {start: [-0.43, -5.94], goal: [3.53, -4.64], time: 526.12}
  - {start: [-0.97, -1.5], goal: [3.09, -0.34], time: 530.02}
  - {start: [3.68, -2.77], goal: [-0.36, -1.87], time: 536.41}
  - {start: [-2.26, 3.21], goal: [3.76, 0.39], time: 545.57}
  - {start: [-2.03, -0.39], goal: [3.43, 2.47], time: 548.51}
  - {start: [3.78, -1.19], goal: [-2.18, 1.29], time: 562.03}
  - {start: [2.6, -5.57], goal: [-2.68, -8.03], time: 564.39}
  - {start: [-1.06, -0.25], goal: [3.62, 0.81], time: 573.72}
  - {start: [3.58, -4.74], goal: [-0.42, -2.7], time: 579.42}
  - {start: [-0.61, -4.54], goal: [3.77, -2.9], time: 580.54}
  - {start: [3.74, -7.15], goal: [-0.44, -5.53], time: 587.28}
  - {start: [3.65, -5.97], goal: [-0.27, -8.19], time: 590.69}
  - {start: [3.69, -2.88], goal: [-0.71, -0.92], time: 593.87}
  - {start: [-1.96, -5.58], goal: [3.66, -7.38], time: 600.95}
  - {start: [3.73, -0.26], goal: [-1.83, 1.18], time: 605.52}
  - {start: [3.24, -1.32], goal: [-2.22, 1.26], time: 626.74}
  - {start: [-1.05, -0.47], goal: [3.71, 1.47], time: 627.54}
  - {start: [3.51, -2.22], goal: [-0.41, -0.62], time: 629.22}
  - {start: [3.18, 0.45], goal: [-2.16, -0.51], time: 629.87}
  - {start: [-0.09, -1.2], goal: [3.61, -2.94], time: 637.65}
  - {start: [-2.05, -1.05], goal: [2.91, 1.13], time: 643.38}
  - {start: [3.63, -4.59], goal: [-0.29, -3.33], time: 650.8}
  - {start: [3.67, 1.67], goal: [-1.17, 2.59], time: 652.41}
  - {start: [-2.67, 2.01], goal: [1.27, 3.41], time: 652.83}
  - {start: [1.16, 3.72], goal: [-2.56, 1.56], time: 657.45}
  - {start: [-2.2, -3.6], goal: [3.18, -2.62], time: 662.69}
  - {start: [-1.27, -0.87], goal: [3.77, 0.57], time: 667.73}
  - {start: [3.45, -6.83], goal: [-0.53, -8.37], time: 673.05}
  - {start: [3.49, -6.96], goal: [-0.73, -8.14], time: 685.54}
  - {start: [3.64, -6.67], goal: [-0.84, -5.25], time: 686.48}
  - {start: [-1.69, -1.08], goal: [3.79, 0.52], time: 697.06}
delta: 0.05
predictor: {name: cv, model_set: hotel}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: hotel/test/biwi_hotel.txt
