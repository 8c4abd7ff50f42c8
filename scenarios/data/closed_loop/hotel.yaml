# hotel_crossing: closed-loop episode set generated from hotel.yaml by
#   covnav scenarios generate hotel.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 3.2 .. 697.4 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 91 degrees.
# Static obstacles: the 179 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-hotel models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: hotel_crossing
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
  - {start: [3.68, -2.94], goal: [-2.24, -2.86], time: 4.85}
  - {start: [-1.15, -3.65], goal: [3.61, -5.69], time: 9.64}
  - {start: [3.69, 1.68], goal: [-0.57, 3.2], time: 15.26}
  - {start: [3.74, -4.97], goal: [-0.4, -4.47], time: 23.34}
  - {start: [-2.62, -5.82], goal: [2.34, -8.36], time: 23.89}
  - {start: [3.46, -1.56], goal: [-1.06, -3.16], time: 26.43}
  - {start: [3.35, -4.68], goal: [-1.27, -6.12], time: 29.2}
  - {start: [3.19, 0.72], goal: [-2.49, 0.6], time: 33}
  - {start: [3.73, -1.17], goal: [-0.89, -0.65], time: 41.72}
  - {start: [3.52, -7.36], goal: [-2.18, -7.6], time: 45.79}
  - {start: [-1.51, -0.89], goal: [3.67, 1.03], time: 49.85}
  - {start: [-2.44, 0.22], goal: [3.3, 2.92], time: 59.23}
  - {start: [-0.78, 0.35], goal: [3.74, 0.75], time: 64.86}
  - {start: [-1.29, 3.17], goal: [3.37, 2.09], time: 70.7}
  - {start: [3.77, 0.09], goal: [-1.81, -2.97], time: 74.59}
  - {start: [-2.47, -1.92], goal: [3.57, -0.7], time: 78.48}
  - {start: [-0.08, -3.75], goal: [3.74, -1.95], time: 85.4}
  - {start: [-0.09, 2.92], goal: [3.75, 1.62], time: 105.53}
  - {start: [3.71, -8.18], goal: [-1.25, -8.14], time: 112.13}
  - {start: [-1.36, -7.3], goal: [2.88, -8.22], time: 114.87}
  - {start: [3.57, -3.92], goal: [-0.59, -5.18], time: 124.67}
  - {start: [-0.76, -7.71], goal: [3.2, -8.77], time: 125.66}
  - {start: [3.54, -8.63], goal: [-1.06, -7.79], time: 134.53}
  - {start: [3.32, -8.43], goal: [-0.84, -7.99], time: 136.51}
  - {start: [-1.17, -8.09], goal: [3.65, -8.33], time: 142.13}
  - {start: [3.73, -8.31], goal: [-1.23, -7.95], time: 155.39}
  - {start: [-1.39, -2.85], goal: [3.73, -3.13], time: 164.62}
  - {start: [3.76, -5.83], goal: [-0.86, -4.97], time: 165.64}
  - {start: [-0.82, -7.99], goal: [3.6, -8.65], time: 167.71}
  - {start: [-0.86, -7.83], goal: [3.6, -8.71], time: 170.13}
  - {start: [3.63, -9.36], goal: [-0.89, -7.18], time: 176.19}
  - {start: [-0.86, -8.21], goal: [3.6, -8.33], time: 180.18}
  - {start: [-0.97, -7.05], goal: [3.71, -9.49], time: 187.55}
  - {start: [3.68, -1.24], goal: [-0.02, 0.42], time: 189.27}
  - {start: [-0.93, -7.89], goal: [3.63, -8.65], time: 191.13}
  - {start: [-0.12, 3.32], goal: [3.72, 2.04], time: 195.13}
  - {start: [3.62, -2.92], goal: [-0.66, -3.16], time: 205.43}
  - {start: [-0.9, -0.96], goal: [3.56, -1.1], time: 207.05}
  - {start: [3.67, -0.93], goal: [-0.85, 1.01], time: 207.16}
  - {start: [-0.76, 1.15], goal: [3.42, 0.35], time: 213.61}
  - {start: [-2.44, 1.15], goal: [3.58, 2.25], time: 221.74}
  - {start: [3.48, 3.15], goal: [-2.32, 2.45], time: 221.98}
  - {start: [-1.17, 3.28], goal: [3.63, 3.14], time: 224.85}
  - {start: [3.59, -5.21], goal: [-0.49, -6.25], time: 231.73}
  - {start: [-0.78, -8.24], goal: [3.62, -8.36], time: 234.77}
  - {start: [3.62, -0.86], goal: [-0.8, 1.06], time: 251.16}
  - {start: [3.73, -0.79], goal: [-1.11, 1.27], time: 255.12}
  - {start: [3.2, 0.27], goal: [-2.6, 3.07], time: 262.9}
  - {start: [-2.1, -0.48], goal: [1.72, 0.96], time: 267.09}
  - {start: [3.73, 1.79], goal: [-1.77, 0.17], time: 267.29}
  - {start: [-2.41, -6.77], goal: [3.71, -3.77], time: 275.03}
  - {start: [3.76, -8.28], goal: [-0.8, -8.28], time: 278.64}
  - {start: [-2.15, -4.34], goal: [1.85, -3.82], time: 284.48}
  - {start: [-2.48, -5.9], goal: [2, -7.92], time: 288.09}
  - {start: [3.57, -5.77], goal: [-0.63, -6.17], time: 295.05}
  - {start: [-1.11, -1.66], goal: [3.65, -0.68], time: 302.39}
  - {start: [-1.96, 1.35], goal: [1.96, 3.29], time: 304.52}
  - {start: [3.71, -3.15], goal: [-1.49, -1.67], time: 319.85}
  - {start: [-2.37, -0.05], goal: [2.31, 2.41], time: 320.88}
  - {start: [-2.23, 0.37], goal: [2.17, 1.99], time: 323.71}
  - {start: [-0.45, -0.34], goal: [3.67, 1.32], time: 367.18}
  - {start: [3.59, -3.78], goal: [-1.53, -1.9], time: 368.39}
  - {start: [3.64, -5.72], goal: [-0.48, -6.72], time: 370.33}
  - {start: [3.74, -8.33], goal: [-1.86, -6.81], time: 373.14}
  - {start: [-2.07, -4.2], goal: [3.15, -1.64], time: 378.66}
  - {start: [3.72, -3.85], goal: [-0.84, -6.47], time: 381.59}
  - {start: [-2.18, -0.49], goal: [3.26, -1.45], time: 386.25}
  - {start: [-1.71, -2.76], goal: [3.63, -3.44], time: 396.16}
  - {start: [-2.19, 2.94], goal: [3.67, 3.02], time: 399.94}
  - {start: [2.82, 3.65], goal: [-1.36, 1.43], time: 403.38}
  - {start: [-1.23, -6.24], goal: [3.61, -6.78], time: 407.85}
  - {start: [-0.84, -8.28], goal: [3.42, -6.64], time: 409.94}
  - {start: [-0.03, -1.88], goal: [3.77, -0.32], time: 414.15}
  - {start: [3.61, 2.43], goal: [-0.83, 1.71], time: 425.08}
  - {start: [-0.92, 1.46], goal: [3.68, 1.34], time: 427.59}
  - {start: [3.71, 2.92], goal: [-0.89, 2.44], time: 431.86}
  - {start: [-0.97, -5.58], goal: [3.75, -6.84], time: 437.54}
  - {start: [-0.31, 2.84], goal: [3.79, 1.62], time: 441.67}
  - {start: [3.78, 2.07], goal: [-0.3, 2.39], time: 443.7}
  - {start: [3.79, 1.06], goal: [-0.29, 2.08], time: 449.18}
  - {start: [3.78, -1.02], goal: [-0.6, 0.58], time: 460.08}
  - {start: [-0.72, -3.4], goal: [3.64, -1.14], time: 462.34}
  - {start: [3.67, -1.07], goal: [-0.73, -1.33], time: 462.99}
  - {start: [-1.22, 0.85], goal: [3.6, 0.93], time: 470.24}
  - {start: [3.72, -8.27], goal: [-0.96, -6.49], time: 473.3}
  - {start: [3.66, -2.82], goal: [-1.62, -0.78], time: 494.23}
  - {start: [-0.84, 2.26], goal: [3.7, 1.24], time: 496.09}
  - {start: [-2.24, 3.14], goal: [2.6, 2.98], time: 504.09}
  - {start: [3.73, -2.41], goal: [-0.19, -4.29], time: 507.53}
  - {start: [3.02, 1.74], goal: [-0.72, 3.58], time: 514.54}
  - {start: [-2.63, -5.98], goal: [3.35, -9.06], time: 523.79}
  - {start: [3.59, 1.89], goal: [-1.03, 1.07], time: 524.8}
  - {start: [3.56, -3.28], goal: [-0.82, -5.46], time: 531.14}
  - {start: [3.64, -3.29], goal: [-0.32, -1.35], time: 537.13}
  - {start: [-2.3, 1.73], goal: [3.7, 0.35], time: 543.86}
  - {start: [3.54, 2.51], goal: [-1.86, 2.57], time: 549.36}
  - {start: [-2.52, -6.54], goal: [2.44, -7.06], time: 562.47}
  - {start: [3.43, -5.03], goal: [-1.77, -3.61], time: 562.78}
  - {start: [-0.27, -3.66], goal: [3.67, -1.54], time: 564.43}
  - {start: [-2.04, -5.97], goal: [3.64, -3.25], time: 575.22}
  - {start: [-1.07, 1.44], goal: [3.75, 2.64], time: 576.91}
  - {start: [-0.49, -8.39], goal: [3.73, -8.53], time: 586.67}
  - {start: [-0.71, 3.11], goal: [3.77, 0.91], time: 591.14}
  - {start: [3.71, -3.82], goal: [-0.89, -4.18], time: 597.74}
  - {start: [3.54, -1.73], goal: [-1.24, -1.87], time: 601.49}
  - {start: [-1.24, 1.33], goal: [3, 1.05], time: 605.17}
  - {start: [3.19, -0.71], goal: [-2.15, 0.65], time: 626.45}
  - {start: [-0.73, -3.65], goal: [3.63, -2.51], time: 629.81}
  - {start: [3.54, -2.24], goal: [-1.64, -4.04], time: 629.9}
  - {start: [3.7, 1.9], goal: [-0.48, 0.92], time: 634.41}
  - {start: [3.53, -0.71], goal: [-1.87, -1.77], time: 638.59}
  - {start: [-2.3, 0.05], goal: [3, 0.35], time: 642.5}
  - {start: [-2.64, 2.91], goal: [1.46, 2.75], time: 645.87}
  - {start: [-2.47, 1.94], goal: [1.33, 3.46], time: 651.55}
  - {start: [-2.21, -1.34], goal: [2.75, 1.46], time: 657.58}
  - {start: [3.73, -8.3], goal: [-0.31, -6.6], time: 667.79}
  - {start: [3.64, -5.92], goal: [-0.8, -7.78], time: 670.41}
  - {start: [0.16, -6.85], goal: [3.78, -8.77], time: 685.37}
  - {start: [-1.03, -3.71], goal: [3.59, -5.95], time: 690.91}
  - {start: [3.61, 1.07], goal: [-1.51, -0.37], time: 697.38}
delta: 0.05
predictor: {name: cv, model_set: hotel}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: hotel/test/biwi_hotel.txt
