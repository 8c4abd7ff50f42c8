# eth_crossing: closed-loop episode set generated from eth.yaml by
#   covnav scenarios generate eth.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 55.2 .. 800.3 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 5 degrees.
# Static obstacles: the 1049 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 0 never-entered patches of fewer than 4 cells were left free. Predicted with the split-eth models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: eth_crossing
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
  - {start: [0.92, 1.95], goal: [0.6, 8.05], time: 56.03}
  - {start: [11.23, 8.23], goal: [9.35, 4.01], time: 67.07}
  - {start: [9.02, 3.06], goal: [8.68, 8.2], time: 72.53}
  - {start: [3.24, 1.83], goal: [3.58, 8.17], time: 76.82}
  - {start: [-2.14, 4.74], goal: [0.88, 1.42], time: 80.03}
  - {start: [4.31, 6.33], goal: [5.01, 2.31], time: 84.98}
  - {start: [4.62, 2.51], goal: [6.28, 7.85], time: 86.77}
  - {start: [12.57, 7.71], goal: [12.55, 3.57], time: 96.73}
  - {start: [5, 8.68], goal: [5.4, 4.1], time: 103.12}
  - {start: [4.98, 4.55], goal: [3.7, 8.77], time: 107.42}
  - {start: [7.77, 8.5], goal: [8.83, 3.14], time: 117.24}
  - {start: [3.98, 3.18], goal: [3.68, 8.62], time: 122.16}
  - {start: [2.06, 3.27], goal: [3.44, 8.51], time: 124.33}
  - {start: [1.12, 2.89], goal: [2.24, 9.11], time: 124.46}
  - {start: [7.45, 7.87], goal: [6.89, 2.39], time: 131.68}
  - {start: [6.24, 2.56], goal: [2.86, 8.48], time: 140.73}
  - {start: [4.59, 2.51], goal: [3.79, 6.47], time: 145.03}
  - {start: [-1.9, 9.77], goal: [-1.1, 1.61], time: 148.91}
  - {start: [7.13, 2.99], goal: [6.83, 8.15], time: 154.89}
  - {start: [6.33, 4.49], goal: [5.43, 8.69], time: 185.53}
  - {start: [11.38, 8.13], goal: [12.84, 3.81], time: 189.95}
  - {start: [7.03, 2.41], goal: [7.85, 6.55], time: 192.29}
  - {start: [7.9, 2.45], goal: [9.54, 6.81], time: 201.36}
  - {start: [7.9, 3.01], goal: [5.9, 7.37], time: 207.34}
  - {start: [2.66, 6.36], goal: [2.74, 1.8], time: 214.53}
  - {start: [0.57, 5.29], goal: [2.51, 9.19], time: 240.47}
  - {start: [-0.14, 4.65], goal: [-0.18, 0.41], time: 245.5}
  - {start: [-1.89, 1.97], goal: [-3.01, 11.63], time: 272.92}
  - {start: [-1.36, 4.73], goal: [-3.54, 8.87], time: 275.32}
  - {start: [7.89, 8.75], goal: [5.23, 3.21], time: 283.67}
  - {start: [1.61, 2.42], goal: [2.77, 8.94], time: 290.87}
  - {start: [4.54, 7.61], goal: [3.9, 2.93], time: 297}
  - {start: [4.49, 2.51], goal: [3.95, 8.03], time: 297.97}
  - {start: [1.01, 1.41], goal: [1.97, 5.91], time: 306.99}
  - {start: [-1.96, 6.81], goal: [-1.04, 0.15], time: 308.3}
  - {start: [4.7, 2.36], goal: [2.24, 5.66], time: 310.28}
  - {start: [10.11, 7.71], goal: [9.15, 2.81], time: 319.24}
  - {start: [13.23, 3.6], goal: [11.19, 7.24], time: 327.49}
  - {start: [5.75, 8.65], goal: [6.49, 4.59], time: 329.44}
  - {start: [3.51, 8.26], goal: [2.19, 2.52], time: 337.19}
  - {start: [-0.94, 0.58], goal: [-1.76, 5.18], time: 341.67}
  - {start: [13.2, 7.4], goal: [12.82, 3.04], time: 345.99}
  - {start: [4.94, 7.03], goal: [5.56, 2.39], time: 350.67}
  - {start: [7.08, 4.29], goal: [8.28, 8.75], time: 359.06}
  - {start: [3.29, 1.86], goal: [3.97, 6.18], time: 363.34}
  - {start: [-0.2, 9.78], goal: [-0.8, 4.62], time: 367.48}
  - {start: [9.32, 2.84], goal: [10.06, 7], time: 371.96}
  - {start: [8.53, 8.43], goal: [9.19, 4.33], time: 410.32}
  - {start: [8.44, 8.53], goal: [7.14, 4.71], time: 416.29}
  - {start: [-3.83, -0.12], goal: [-0.67, 9.18], time: 419.61}
  - {start: [1.83, 2.72], goal: [0.03, 6.4], time: 423.04}
  - {start: [1.44, 1.4], goal: [0.42, 7.72], time: 423.96}
  - {start: [6.46, 7.27], goal: [5.34, 3.31], time: 431.35}
  - {start: [4.33, 2.39], goal: [3.83, 8.55], time: 433.37}
  - {start: [11.41, 8.1], goal: [12.63, 4.06], time: 439.03}
  - {start: [7.66, 8.35], goal: [9.36, 3.97], time: 451.25}
  - {start: [-3.08, 1.65], goal: [-3.08, 11.39], time: 455.71}
  - {start: [1.48, 6.45], goal: [0.94, 1.37], time: 461.97}
  - {start: [6.74, 8.25], goal: [7.54, 2.67], time: 470.92}
  - {start: [1.69, 7.61], goal: [4.55, 2.51], time: 471.57}
  - {start: [6.61, 2.69], goal: [8.29, 8.53], time: 472.59}
  - {start: [-3.57, 7.78], goal: [-0.19, 0.78], time: 480.66}
  - {start: [6.24, 2.48], goal: [5.7, 6.7], time: 485.11}
  - {start: [10.59, 7.72], goal: [9.09, 3.12], time: 489.88}
  - {start: [7.42, 2.45], goal: [5.82, 6.47], time: 499.33}
  - {start: [2.02, 3.95], goal: [3.74, 8.55], time: 506.06}
  - {start: [1.01, 2.16], goal: [-1.15, 8.54], time: 510.81}
  - {start: [-2.25, 2.83], goal: [-3.51, 6.65], time: 518.49}
  - {start: [7.84, 2.62], goal: [6.3, 7.58], time: 521.24}
  - {start: [8.26, 7.37], goal: [8.4, 3.03], time: 523.97}
  - {start: [-6, 4], goal: [-3.52, 9.76], time: 527.46}
  - {start: [0.41, 1.37], goal: [-3.03, 8.91], time: 536.37}
  - {start: [2.81, 2.95], goal: [5.15, 8.09], time: 542.5}
  - {start: [-1.35, 10.86], goal: [-1.69, 6.32], time: 548.58}
  - {start: [-1.51, 6.51], goal: [-1.53, 10.67], time: 549.85}
  - {start: [0.89, 1.53], goal: [0.01, 7.01], time: 558.08}
  - {start: [9.36, 3.43], goal: [7.96, 8.71], time: 563.88}
  - {start: [10.09, 7.66], goal: [9.33, 3.44], time: 570.09}
  - {start: [8.67, 2.84], goal: [11.21, 8.16], time: 572.5}
  - {start: [5.14, 2.45], goal: [6.96, 7.75], time: 586.98}
  - {start: [12.71, 3.35], goal: [11.17, 7.13], time: 592}
  - {start: [7.1, 7.03], goal: [7.38, 2.57], time: 597.41}
  - {start: [3.71, 7.83], goal: [3.53, 2.57], time: 604.08}
  - {start: [5.67, 3.49], goal: [5.05, 8.59], time: 608.53}
  - {start: [-0.12, 4.42], goal: [-1.32, 8.26], time: 616.47}
  - {start: [-0.15, 9.36], goal: [-1.95, 5.64], time: 619.04}
  - {start: [-3.03, 7.39], goal: [0.65, 1.33], time: 625.8}
  - {start: [4.67, 7.14], goal: [4.37, 2.36], time: 628.03}
  - {start: [-0.27, 9.19], goal: [-0.21, 4.31], time: 633.42}
  - {start: [-0.69, 5.36], goal: [1.33, 9.26], time: 641.65}
  - {start: [-2.69, 10.57], goal: [-4.87, 5.23], time: 642.27}
  - {start: [-0.65, 7.28], goal: [1.61, 1.5], time: 643.92}
  - {start: [4.1, 7.17], goal: [4.12, 3.15], time: 647.74}
  - {start: [3.96, 8.61], goal: [3.82, 1.93], time: 652.33}
  - {start: [-3.26, 3.28], goal: [-1.86, 8.2], time: 657.16}
  - {start: [0.72, 3.94], goal: [-1.3, 8.32], time: 660.33}
  - {start: [2.89, 1.98], goal: [-1.33, 10.66], time: 665.44}
  - {start: [12.74, 2.96], goal: [11.28, 7.22], time: 671.52}
  - {start: [11.23, 7.99], goal: [10.79, 3.35], time: 673.09}
  - {start: [13.02, 3.19], goal: [13.32, 7.21], time: 680.85}
  - {start: [-1.36, 0], goal: [-2.78, 3.8], time: 684.91}
  - {start: [0.02, 0.98], goal: [-2.3, 6.46], time: 690.27}
  - {start: [4.93, 8.62], goal: [3.29, 4.34], time: 699.53}
  - {start: [-4.06, 7.07], goal: [0.22, 0.93], time: 706.03}
  - {start: [-2.2, 7.42], goal: [-3.34, 0.14], time: 707.28}
  - {start: [0.79, 9.62], goal: [0.23, 3.74], time: 716.56}
  - {start: [10.89, 7.88], goal: [12.65, 3.34], time: 724.97}
  - {start: [8.15, 3.8], goal: [6.31, 7.54], time: 729.09}
  - {start: [11.33, 7.85], goal: [13.17, 3.41], time: 733.04}
  - {start: [7.98, 2.87], goal: [6, 7.81], time: 742.22}
  - {start: [7.63, 8.41], goal: [9.65, 3.85], time: 746.05}
  - {start: [-4, 7.89], goal: [-4.86, 1.23], time: 748.87}
  - {start: [-0.48, 0.61], goal: [-2, 9.43], time: 755.52}
  - {start: [-0.86, 2.15], goal: [-3.86, 8.33], time: 757.58}
  - {start: [8.19, 2.91], goal: [7.53, 7.03], time: 765.19}
  - {start: [8.63, 8.32], goal: [6.31, 2.5], time: 769.95}
  - {start: [3.3, 1.84], goal: [3.92, 6.38], time: 776.08}
  - {start: [-2.78, 7.7], goal: [-2.7, 3.04], time: 787.91}
  - {start: [4.2, 6.53], goal: [4.2, 2.33], time: 790.48}
  - {start: [-1.57, 7], goal: [0.33, 1.04], time: 798.48}
delta: 0.05
predictor: {name: cv, model_set: eth}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd:
  source: eth_ucy
  file: eth/test/biwi_eth.txt
