# eth_crossing_dev: closed-loop episode set generated from eth.yaml by
#   covnav scenarios generate eth.yaml --part development --episodes 120 --seed 2
# 120 closed-loop episodes (covnav scenarios generate, seed 2), start times 55.2 .. 800.3 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 5 degrees.
# Static obstacles: the 1049 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-eth models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: eth_crossing_dev
map:
  bounds: {min: [-8.7, -4.2], max: [15.4, 14.2]}
  obstacles:
    - box: {center: [3.55, -3.95], half_extents: [12.25, 0.25]}
    - box: {center: [-6.7, -3.45], half_extents: [2, 0.25]}
    - box: {center: [6.05, -3.45], half_extents: [9.75, 0.25]}
    - box: {center: [6.3, -2.95], half_extents: [9.5, 0.25]}
    - box: {center: [6.55, -2.2], half_extents: [9.25, 0.5]}
    - box: {center: [6.8, -1.45], half_extents: [9, 0.25]}
    - box: {center: [7.05, -0.95], half_extents: [8.75, 0.25]}
    - box: {center: [7.55, -0.45], half_extents: [8.25, 0.25]}
    - box: {center: [8.05, 0.05], half_extents: [7.75, 0.25]}
    - box: {center: [-6.95, -1.2], half_extents: [1.75, 2]}
    - box: {center: [8.3, 0.55], half_extents: [7.5, 0.25]}
    - box: {center: [9.05, 1.05], half_extents: [6.75, 0.25]}
    - box: {center: [-7.45, 1.3], half_extents: [1.25, 0.5]}
    - box: {center: [10.05, 1.55], half_extents: [5.75, 0.25]}
    - box: {center: [12.05, 2.05], half_extents: [3.75, 0.25]}
    - box: {center: [-6.95, 2.3], half_extents: [1.75, 0.5]}
    - box: {center: [11.05, 2.55], half_extents: [1.25, 0.25]}
    - box: {center: [14.55, 2.55], half_extents: [1.25, 0.25]}
    - box: {center: [-7.95, 3.05], half_extents: [0.75, 0.25]}
    - box: {center: [11.55, 3.05], half_extents: [0.25, 0.25]}
    - box: {center: [14.8, 3.55], half_extents: [1, 0.75]}
    - box: {center: [-8.45, 4.05], half_extents: [0.25, 0.75]}
    - box: {center: [15.05, 4.55], half_extents: [0.75, 0.25]}
    - box: {center: [-7.95, 5.55], half_extents: [0.75, 0.75]}
    - box: {center: [15.3, 5.55], half_extents: [0.5, 0.75]}
    - box: {center: [-7.7, 6.55], half_extents: [1, 0.25]}
    - box: {center: [15.05, 6.8], half_extents: [0.75, 0.5]}
    - box: {center: [-7.95, 7.3], half_extents: [0.75, 0.5]}
    - box: {center: [14.8, 7.55], half_extents: [1, 0.25]}
    - box: {center: [14.55, 8.05], half_extents: [1.25, 0.25]}
    - box: {center: [10.05, 8.55], half_extents: [0.75, 0.25]}
    - box: {center: [13.8, 8.55], half_extents: [2, 0.25]}
    - box: {center: [-7.7, 8.55], half_extents: [1, 0.75]}
    - box: {center: [7.05, 9.05], half_extents: [0.25, 0.25]}
    - box: {center: [12.3, 9.05], half_extents: [3.5, 0.25]}
    - box: {center: [-6.95, 9.55], half_extents: [1.75, 0.25]}
    - box: {center: [9.55, 9.55], half_extents: [6.25, 0.25]}
    - box: {center: [-6.45, 10.05], half_extents: [2.25, 0.25]}
    - box: {center: [8.55, 10.05], half_extents: [7.25, 0.25]}
    - box: {center: [8.05, 10.55], half_extents: [7.75, 0.25]}
    - box: {center: [-6.2, 10.8], half_extents: [2.5, 0.5]}
    - box: {center: [7.55, 11.05], half_extents: [8.25, 0.25]}
    - box: {center: [-6.45, 11.55], half_extents: [2.25, 0.25]}
    - box: {center: [7.3, 11.55], half_extents: [8.5, 0.25]}
    - box: {center: [-6.95, 12.05], half_extents: [1.75, 0.25]}
    - box: {center: [7.05, 12.05], half_extents: [8.75, 0.25]}
    - box: {center: [-7.2, 12.55], half_extents: [1.5, 0.25]}
    - box: {center: [-6.95, 13.05], half_extents: [1.75, 0.25]}
    - box: {center: [-3.95, 13.05], half_extents: [0.25, 0.25]}
    - box: {center: [6.8, 12.8], half_extents: [9, 0.5]}
    - box: {center: [-6.2, 13.55], half_extents: [2.5, 0.25]}
    - box: {center: [6.55, 13.55], half_extents: [9.25, 0.25]}
    - box: {center: [3.55, 14.05], half_extents: [12.25, 0.25]}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [2.09, 7.84], goal: [4.03, 2.68], time: 60.81}
  - {start: [9.18, 2.94], goal: [9.04, 7.08], time: 61.77}
  - {start: [10.04, 3.45], goal: [7.94, 6.97], time: 70.26}
  - {start: [2.09, 9.28], goal: [2.29, 4], time: 77.48}
  - {start: [7.47, 2.73], goal: [9.35, 7.75], time: 80.97}
  - {start: [1.89, 1.66], goal: [0.81, 7], time: 88.71}
  - {start: [9.19, 2.8], goal: [6.47, 7.88], time: 93.46}
  - {start: [0.07, 1.5], goal: [-1.51, 5.52], time: 100.81}
  - {start: [4.33, 8.7], goal: [4.35, 4.62], time: 107.03}
  - {start: [12.89, 3], goal: [10.85, 7.88], time: 116.31}
  - {start: [3.61, 3.19], goal: [1.89, 8.59], time: 120.33}
  - {start: [0.43, 9.74], goal: [-1.53, 2.68], time: 125.89}
  - {start: [4.32, 7.19], goal: [4.72, 2.47], time: 129.87}
  - {start: [3.81, 7.09], goal: [6.19, 2.73], time: 141.81}
  - {start: [3.21, 2.04], goal: [1.59, 7.14], time: 146.49}
  - {start: [-1.1, 2.55], goal: [0.68, 6.99], time: 147.57}
  - {start: [5.12, 3.92], goal: [5.84, 8.68], time: 152.37}
  - {start: [5.89, 8.44], goal: [8.07, 2.7], time: 155.08}
  - {start: [8.05, 8.65], goal: [6.39, 3.33], time: 184.95}
  - {start: [12.28, 7.72], goal: [12.7, 3.32], time: 190.31}
  - {start: [5.84, 2.79], goal: [3.64, 8.49], time: 192.76}
  - {start: [7.63, 2.33], goal: [5.75, 6.09], time: 202.37}
  - {start: [-0.85, 0.25], goal: [-1.25, 5.29], time: 209.45}
  - {start: [0.18, 0.84], goal: [-0.38, 5.52], time: 213.18}
  - {start: [4.37, 6.53], goal: [2.99, 2.31], time: 213.29}
  - {start: [2.35, 9.29], goal: [0.73, 5.19], time: 239.4}
  - {start: [-0.03, 4.58], goal: [-0.29, 0.48], time: 244.97}
  - {start: [-0.64, 0.69], goal: [-2.58, 8.27], time: 273.52}
  - {start: [-2.85, 0.29], goal: [-0.37, 8.67], time: 273.93}
  - {start: [-2.2, 3.03], goal: [-2.42, 7.57], time: 274.49}
  - {start: [0.11, 0.75], goal: [-0.67, 4.77], time: 277.3}
  - {start: [0.93, 3.72], goal: [1.87, 8.2], time: 278.19}
  - {start: [-0.01, 0.68], goal: [-0.55, 4.84], time: 280.62}
  - {start: [12.61, 7.71], goal: [12.43, 3.31], time: 284.21}
  - {start: [8.53, 8.4], goal: [6.27, 3.74], time: 284.82}
  - {start: [3.24, 8.89], goal: [4.22, 3.01], time: 289.32}
  - {start: [7.91, 8.64], goal: [7.99, 3.34], time: 292.59}
  - {start: [4.82, 7.52], goal: [5.86, 3.02], time: 299.58}
  - {start: [11.16, 8.09], goal: [12.82, 3.15], time: 302.95}
  - {start: [7.88, 4.1], goal: [9.48, 7.78], time: 303.97}
  - {start: [11.46, 7.46], goal: [10.1, 3.4], time: 311.79}
  - {start: [1.07, 9.04], goal: [3.85, 2.18], time: 320.43}
  - {start: [7.88, 8.51], goal: [6.52, 3.07], time: 325.66}
  - {start: [5.69, 3.48], goal: [4.51, 8.02], time: 329.65}
  - {start: [3.25, 7.56], goal: [2.11, 3.64], time: 340.13}
  - {start: [10.61, 7.69], goal: [9.73, 3.37], time: 346.82}
  - {start: [6.32, 2.47], goal: [6.58, 6.89], time: 347.24}
  - {start: [8.72, 4.35], goal: [8.32, 8.73], time: 359.38}
  - {start: [2.43, 4.35], goal: [-0.19, 9.75], time: 364.21}
  - {start: [3.82, 1.94], goal: [1.12, 5.86], time: 365.76}
  - {start: [10.38, 6.87], goal: [9, 2.97], time: 373.44}
  - {start: [8.23, 8.67], goal: [9.49, 4.09], time: 411.4}
  - {start: [-2.44, 3.06], goal: [-0.88, 7.1], time: 420.05}
  - {start: [-3.33, 8.07], goal: [-1.17, 0.99], time: 420.94}
  - {start: [2.02, 8.33], goal: [1.68, 3.25], time: 422.65}
  - {start: [4.66, 8.6], goal: [5.36, 4.02], time: 432.92}
  - {start: [8.98, 3.6], goal: [8.36, 8.74], time: 435.85}
  - {start: [8.65, 8.29], goal: [10.41, 4.17], time: 437.64}
  - {start: [7.9, 2.38], goal: [9.54, 6.64], time: 448.53}
  - {start: [4.22, 7.92], goal: [4.9, 3.6], time: 457.89}
  - {start: [2.73, 2.28], goal: [5.05, 8.56], time: 464.71}
  - {start: [2.47, 8.98], goal: [3.21, 1.94], time: 465.55}
  - {start: [8.8, 3.21], goal: [10.66, 7.61], time: 476.74}
  - {start: [-3.36, 7.36], goal: [-0.4, 1.2], time: 481.66}
  - {start: [6.92, 8.27], goal: [6.02, 3.63], time: 488.04}
  - {start: [10.19, 7.62], goal: [9.49, 3.22], time: 488.28}
  - {start: [2.72, 9.27], goal: [4.6, 4.63], time: 492.87}
  - {start: [7.48, 8.2], goal: [9.92, 3.42], time: 496.46}
  - {start: [5.65, 8.57], goal: [4.93, 4.15], time: 502.95}
  - {start: [2.22, 3.72], goal: [1.06, 8.72], time: 510.24}
  - {start: [13.01, 3.17], goal: [11.57, 7.15], time: 515.34}
  - {start: [-4.05, 4.22], goal: [-3.33, 9.74], time: 524.05}
  - {start: [-4.72, 0.93], goal: [-4.54, 5.19], time: 527.22}
  - {start: [-0.13, 3.07], goal: [0.39, 7.29], time: 538.75}
  - {start: [-1.94, 6.3], goal: [-2.68, 10.52], time: 542.04}
  - {start: [-2.81, 6.38], goal: [-2.57, 10.66], time: 549.1}
  - {start: [2.29, 2.1], goal: [0.51, 8.84], time: 556.87}
  - {start: [-3.22, 4.01], goal: [-2.6, 12.07], time: 558.61}
  - {start: [8.82, 2.92], goal: [8.34, 8.3], time: 564.39}
  - {start: [11.54, 7.89], goal: [10.02, 3.39], time: 570.7}
  - {start: [12.62, 7.34], goal: [12.7, 2.88], time: 587.8}
  - {start: [9.75, 7.75], goal: [7.97, 3.29], time: 592.53}
  - {start: [12.73, 2.81], goal: [12.99, 6.81], time: 596.8}
  - {start: [1.67, 1.46], goal: [-0.17, 5.76], time: 602.63}
  - {start: [7.86, 8.61], goal: [7.22, 4.05], time: 609.64}
  - {start: [-4.93, 6.89], goal: [-3.51, 2.41], time: 617.26}
  - {start: [-0.26, 7.5], goal: [1.94, 3.3], time: 618.65}
  - {start: [1.59, 7.34], goal: [0.09, 3.46], time: 622.67}
  - {start: [-2.06, 10.71], goal: [-2.44, 5.85], time: 627.2}
  - {start: [1.29, 9.37], goal: [0.43, 4.17], time: 629.52}
  - {start: [12.15, 4.03], goal: [10.61, 7.79], time: 638.36}
  - {start: [6.74, 8.32], goal: [8.36, 3.36], time: 641.7}
  - {start: [2.97, 6.45], goal: [1.51, 2.55], time: 647.51}
  - {start: [6, 2.49], goal: [6.04, 7.59], time: 649.91}
  - {start: [-0.13, 1.17], goal: [-2.59, 8.29], time: 655.29}
  - {start: [-1.48, 7.91], goal: [-3.64, 3.57], time: 660}
  - {start: [8.09, 8.77], goal: [8.29, 4.43], time: 667.14}
  - {start: [3.16, 3.28], goal: [1.62, 8.26], time: 675.58}
  - {start: [-1.58, 4.84], goal: [0.04, 9.76], time: 677.14}
  - {start: [8.71, 2.83], goal: [9.51, 7.27], time: 679.93}
  - {start: [-0.82, 0.21], goal: [0.78, 8.11], time: 688.15}
  - {start: [-0.95, 9.49], goal: [-2.97, 2.41], time: 690.27}
  - {start: [1.87, 4.31], goal: [2.71, 9.17], time: 697.62}
  - {start: [-0.66, 9.4], goal: [-1.7, 0.54], time: 705.65}
  - {start: [-3.6, 0.71], goal: [-1.94, 6.95], time: 711.52}
  - {start: [8.57, 2.83], goal: [9.47, 7.19], time: 718.33}
  - {start: [6.61, 2.65], goal: [5.21, 8.79], time: 725.73}
  - {start: [11.63, 7.79], goal: [10.09, 3.67], time: 731.09}
  - {start: [13.26, 3.4], goal: [11.24, 7.86], time: 732.48}
  - {start: [6.46, 8.15], goal: [7.52, 2.53], time: 742.93}
  - {start: [-5.1, 1.37], goal: [-3.56, 9.67], time: 745.92}
  - {start: [-3.55, 3.71], goal: [-0.01, 1.07], time: 747.33}
  - {start: [1.18, 1.34], goal: [-0.3, 5.7], time: 750.87}
  - {start: [5.15, 7.11], goal: [6.69, 2.89], time: 763}
  - {start: [10.68, 3.38], goal: [11.38, 7.76], time: 764.51}
  - {start: [7.5, 7.69], goal: [9.6, 4.05], time: 771.96}
  - {start: [3.77, 6.58], goal: [5.47, 2.54], time: 777.65}
  - {start: [4.29, 6.64], goal: [6.05, 2.46], time: 787.64}
  - {start: [2.72, 6.31], goal: [2.24, 1.93], time: 789.57}
  - {start: [-2.89, 1.81], goal: [-1.35, 8.73], time: 796.19}
delta: 0.05
predictor: {name: cv, model_set: eth}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: eth/test/biwi_eth.txt
