# univ_replace_dev: closed-loop episode set generated from univ.yaml by
#   covnav scenarios generate univ.yaml --protocol replace --part development --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace --part development, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time; removed from the crowd). Of 434 pedestrians 227 qualify; left out: 68 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 24 with an end in or beside a static obstacle or not connected, 87 with another pedestrian within 0.7 m of the start, 28 whose time limit (3.0 x length / v_max) ends after the recording. The development set: the pedestrians after the evaluation set's 100 in the seeded order.
# Static obstacles: the 344 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 2 never-entered patches of fewer than 4 cells were left free. Predicted with the split-univ models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: univ_replace_dev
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
  - {start: [15.01, 7.54], goal: [12.41, 13.42], time: 0, replaces: 273}
  - {start: [9.32, 0.48], goal: [15.12, 0.89], time: 0, replaces: 22}
  - {start: [14.08, 3.2], goal: [0, 7.76], time: 0, replaces: 8}
  - {start: [6.08, 3.6], goal: [14.82, 11.21], time: 0, replaces: 3}
  - {start: [9.05, 6.04], goal: [15.2, 7.06], time: 0, replaces: 1}
  - {start: [9.79, 1.53], goal: [14.87, 1.66], time: 0, replaces: 21}
  - {start: [2.27, 6.21], goal: [15.12, 8.33], time: 0, replaces: 4}
  - {start: [13.68, 6.54], goal: [1.25, 13.6], time: 0, replaces: 5}
  - {start: [7.68, 4.7], goal: [0.25, 6.36], time: 0, replaces: 217}
  - {start: [10.97, 12.86], goal: [0.08, 7.97], time: 0, replaces: 25}
  - {start: [0.84, 3.95], goal: [14.87, 9.54], time: 0.4, replaces: 23}
  - {start: [15.09, 0.9], goal: [0.06, 6.5], time: 0.8, replaces: 17}
  - {start: [14.85, 4.64], goal: [0.26, 4.99], time: 2, replaces: 19}
  - {start: [0.36, 8.47], goal: [14.94, 8.98], time: 2, replaces: 75}
  - {start: [0.29, 7.76], goal: [14.6, 2.76], time: 2.4, replaces: 76}
  - {start: [14.81, 8.57], goal: [1.88, 13.69], time: 5.6, replaces: 26}
  - {start: [15.02, 1.88], goal: [0.23, 5.29], time: 6.8, replaces: 27}
  - {start: [0.35, 7.38], goal: [15.25, 7.95], time: 7.6, replaces: 77}
  - {start: [14.96, 6.48], goal: [11.02, 13.57], time: 10.4, replaces: 32}
  - {start: [7.57, 11.68], goal: [0.2, 7.98], time: 12.8, replaces: 315}
  - {start: [0.22, 4.12], goal: [15.19, 7.06], time: 25.2, replaces: 232}
  - {start: [12.96, 12.46], goal: [15.19, 4.35], time: 33.2, replaces: 340}
  - {start: [0.33, 6.71], goal: [15.15, 9.77], time: 34.4, replaces: 90}
  - {start: [14.9, 1.49], goal: [12.12, 13.04], time: 36.4, replaces: 51}
  - {start: [0.35, 7.49], goal: [14.74, 8.21], time: 36.8, replaces: 92}
  - {start: [12.33, 12.36], goal: [14.92, 5.37], time: 38.8, replaces: 341}
  - {start: [14.66, 5.79], goal: [1.35, 13.6], time: 44.8, replaces: 54}
  - {start: [15.26, 8.84], goal: [12.18, 13.57], time: 46, replaces: 313}
  - {start: [0.25, 5.8], goal: [15.17, 3.48], time: 50, replaces: 97}
  - {start: [0.34, 7.33], goal: [9.34, 11.3], time: 50.4, replaces: 98}
  - {start: [15.01, 1.36], goal: [0.39, 5.53], time: 53.2, replaces: 59}
  - {start: [7.71, 2.67], goal: [0.08, 3.59], time: 59.2, replaces: 412}
  - {start: [15.23, 6.92], goal: [0.29, 6.75], time: 61.6, replaces: 64}
  - {start: [14.73, 10.08], goal: [0.07, 8.3], time: 66.4, replaces: 237}
  - {start: [12.81, 4.18], goal: [0.22, 7.08], time: 69.2, replaces: 425}
  - {start: [14.91, 8.36], goal: [-0.02, 7.42], time: 69.6, replaces: 70}
  - {start: [1.01, 13.58], goal: [5.65, 11.07], time: 72.8, replaces: 240}
  - {start: [0.2, 7.1], goal: [14.95, 11.29], time: 79.2, replaces: 243}
  - {start: [14.91, 7.43], goal: [11.21, 12.43], time: 82, replaces: 119}
  - {start: [13.23, 12.57], goal: [0.53, 7.84], time: 86.4, replaces: 377}
  - {start: [0.3, 4.26], goal: [14.92, 4.48], time: 87.2, replaces: 246}
  - {start: [14.61, 7.22], goal: [0.01, 7.79], time: 87.6, replaces: 120}
  - {start: [14.95, 8.11], goal: [0.33, 6.94], time: 88.8, replaces: 123}
  - {start: [14.9, 6.09], goal: [0.97, 13.62], time: 89.6, replaces: 124}
  - {start: [15.04, 4.06], goal: [1.27, 13.53], time: 92.4, replaces: 131}
  - {start: [14.57, 4.95], goal: [0.63, 13.47], time: 92.4, replaces: 129}
  - {start: [0.29, 3.56], goal: [14.86, 4.54], time: 92.4, replaces: 249}
  - {start: [0.32, 3.2], goal: [9.79, 0.05], time: 93.6, replaces: 250}
  - {start: [14.98, 5.2], goal: [2.09, 13.61], time: 93.6, replaces: 134}
  - {start: [14.82, 4.29], goal: [0.28, 6.17], time: 94, replaces: 135}
  - {start: [15.24, 2.1], goal: [15.04, 11.33], time: 99.2, replaces: 386}
  - {start: [15.03, 5.25], goal: [0.13, 6.19], time: 99.6, replaces: 139}
  - {start: [0.03, 6.79], goal: [15.08, 11.1], time: 100, replaces: 253}
  - {start: [15.08, 5.93], goal: [0.44, 6.38], time: 101.2, replaces: 141}
  - {start: [0.23, 7.35], goal: [8.42, 9.78], time: 106.8, replaces: 257}
  - {start: [13.17, 12.36], goal: [0.5, 7.68], time: 108.8, replaces: 143}
  - {start: [13.08, 12.65], goal: [0.19, 7.01], time: 110.4, replaces: 145}
  - {start: [10.47, 12.79], goal: [14.92, 3.84], time: 113.2, replaces: 354}
  - {start: [15.01, 1.47], goal: [0.15, 4.92], time: 113.6, replaces: 147}
  - {start: [14.73, 1.81], goal: [0.27, 7.12], time: 118, replaces: 149}
  - {start: [14.61, 0.87], goal: [0.3, 6.63], time: 118, replaces: 148}
  - {start: [14.96, 9.42], goal: [11.33, 13.5], time: 119.2, replaces: 387}
  - {start: [14.83, 9.8], goal: [11.02, 13.67], time: 121.6, replaces: 389}
  - {start: [13.91, 12.09], goal: [14.84, 4.41], time: 121.6, replaces: 391}
  - {start: [14.61, 3.75], goal: [0.22, 5.79], time: 124.4, replaces: 152}
  - {start: [7.21, 11.11], goal: [0.22, 6.83], time: 124.8, replaces: 330}
  - {start: [14.46, 2.56], goal: [0.32, 5.18], time: 124.8, replaces: 153}
  - {start: [0.52, 6.1], goal: [14.94, 9.69], time: 127.2, replaces: 260}
  - {start: [14.99, 5.94], goal: [13.05, 12.63], time: 129.2, replaces: 157}
  - {start: [14.67, 7.18], goal: [1.58, 13.62], time: 129.2, replaces: 156}
  - {start: [0.33, 5.53], goal: [7.73, 5.71], time: 129.6, replaces: 261}
  - {start: [14.86, 9.8], goal: [11.28, 13.25], time: 130, replaces: 393}
  - {start: [4.94, -0.14], goal: [0.22, 4.93], time: 130.8, replaces: 415}
  - {start: [5.76, -0.16], goal: [0.15, 5.73], time: 130.8, replaces: 416}
  - {start: [14.93, 6.74], goal: [1, 13.66], time: 131.2, replaces: 158}
  - {start: [11.31, 13.56], goal: [15.05, 2.82], time: 137.6, replaces: 359}
  - {start: [15.09, 6.1], goal: [15.17, 11.16], time: 138.4, replaces: 397}
  - {start: [0.21, 7.26], goal: [14.87, 8.75], time: 140.8, replaces: 166}
  - {start: [0.33, 5.58], goal: [15.02, 9.35], time: 143.6, replaces: 167}
  - {start: [7.35, 11.91], goal: [14.99, 3.39], time: 144.8, replaces: 333}
  - {start: [14.74, 7.4], goal: [10.42, 6.81], time: 146, replaces: 279}
  - {start: [0.13, 7.05], goal: [12.06, 13.49], time: 148, replaces: 169}
  - {start: [14.86, 3.85], goal: [0.19, 3.65], time: 148.4, replaces: 282}
  - {start: [14.8, 9.77], goal: [11.97, 13.5], time: 148.8, replaces: 399}
  - {start: [0.29, 4.32], goal: [14.92, 2.84], time: 149.6, replaces: 170}
  - {start: [14.84, 8.52], goal: [13.06, 13.66], time: 151.6, replaces: 284}
  - {start: [0.21, 4.73], goal: [15.1, 3.85], time: 155.2, replaces: 174}
  - {start: [14.44, 12.51], goal: [1.03, 13.55], time: 155.6, replaces: 362}
  - {start: [14.64, 5.27], goal: [1.05, 13.51], time: 160, replaces: 177}
  - {start: [14.61, 6.94], goal: [0.38, 3.37], time: 160.8, replaces: 287}
  - {start: [0.26, 4.67], goal: [11.64, 13.59], time: 164.8, replaces: 181}
  - {start: [14.59, 7.71], goal: [1.61, 13.47], time: 166.4, replaces: 182}
  - {start: [0.33, 4.69], goal: [15, 1.45], time: 168.4, replaces: 183}
  - {start: [0.24, 5.85], goal: [14.84, 6.47], time: 170, replaces: 186}
  - {start: [14.77, 4.01], goal: [0.42, 5.99], time: 170, replaces: 185}
  - {start: [15.16, 3.93], goal: [12.59, 13.59], time: 171.2, replaces: 188}
  - {start: [14.8, 6.41], goal: [9.82, 11.27], time: 182.8, replaces: 196}
  - {start: [14.96, 7.25], goal: [9.82, 11.82], time: 182.8, replaces: 197}
  - {start: [14.84, 0.56], goal: [11.11, 5.78], time: 197.2, replaces: 207}
  - {start: [5.11, 11.82], goal: [10.68, 12.45], time: 200.4, replaces: 337}
delta: 0.05
predictor: {name: cv, model_set: univ}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, horizon: 4.8, pedestrian_radius: 0.3, max_pedestrian_speed: 2}
crowd:
  source: eth_ucy
  file: univ/test/students003.txt
