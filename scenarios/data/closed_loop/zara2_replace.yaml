# zara2_replace: closed-loop episode set generated from zara2.yaml by
#   covnav scenarios generate zara2.yaml --protocol replace --episodes 100 --seed 1
# 100 closed-loop episodes (covnav scenarios generate --protocol replace, seed 1): the robot replaces a recorded pedestrian (start and goal: their first and last recorded
# positions, start time: their first time; removed from the crowd). Of 204 pedestrians 107 qualify; left out: 6 walking less than 4.0 m, 0 with an end within 0.5 m of the map's edge,
# 52 with an end in or beside a static obstacle or not connected, 23 with another pedestrian within 0.7 m of the start, 16 whose time limit (3.0 x length / v_max) ends after the recording. The evaluation set: the first 100 in the seeded order.
# Static obstacles: the 554 cells of 0.50 m that no pedestrian (a 0.30 m disc along each recorded track) entered in the whole recording, as boxes;
# 1 never-entered patches of fewer than 4 cells were left free. Predicted with the split-zara2 models (trained without this scene).
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: zara2_replace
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
  - {start: [-0.03, 6.83], goal: [15.3, 5.91], time: 8.8, replaces: 4}
  - {start: [-0, 5.13], goal: [15.13, 5.18], time: 15.2, replaces: 8}
  - {start: [0.13, 5.64], goal: [15.26, 4.83], time: 17.2, replaces: 11}
  - {start: [0.15, 4.32], goal: [15.03, 3.63], time: 18, replaces: 12}
  - {start: [-0.01, 5.2], goal: [15.15, 4.27], time: 18, replaces: 13}
  - {start: [15.26, 5.22], goal: [0.15, 9.84], time: 22.4, replaces: 15}
  - {start: [0.31, 5.17], goal: [15.2, 4.75], time: 39.6, replaces: 19}
  - {start: [13.19, 13.65], goal: [0.1, 7.54], time: 46.4, replaces: 20}
  - {start: [0.34, 4.13], goal: [15.25, 4.05], time: 46.8, replaces: 22}
  - {start: [0.06, 5.18], goal: [15.24, 4.46], time: 47.6, replaces: 23}
  - {start: [0.09, 4.13], goal: [15.43, 4.16], time: 48.8, replaces: 27}
  - {start: [15.15, 4.02], goal: [-0.13, 3.75], time: 48.8, replaces: 26}
  - {start: [0.38, 4.92], goal: [15.22, 4.18], time: 49.2, replaces: 28}
  - {start: [0.17, 4.52], goal: [15.3, 4.06], time: 54, replaces: 31}
  - {start: [0.29, 5.59], goal: [15.42, 5.03], time: 56.8, replaces: 32}
  - {start: [15.12, 4.96], goal: [0.3, 9.55], time: 60.4, replaces: 34}
  - {start: [15.16, 6.91], goal: [0.11, 6.74], time: 62.4, replaces: 36}
  - {start: [0.2, 9.87], goal: [-0.14, 3.91], time: 62.4, replaces: 38}
  - {start: [0.33, 4.61], goal: [13.83, 12.27], time: 72, replaces: 41}
  - {start: [0.2, 4.82], goal: [15.46, 4.03], time: 77.2, replaces: 42}
  - {start: [15.23, 4.35], goal: [0.6, -0.19], time: 78.4, replaces: 43}
  - {start: [15, 5.44], goal: [-0.26, 5.5], time: 82.8, replaces: 45}
  - {start: [15.26, 5.65], goal: [0.22, 6.42], time: 83.2, replaces: 46}
  - {start: [14.97, 7.66], goal: [-0.22, 6.12], time: 83.6, replaces: 47}
  - {start: [14.99, 5.26], goal: [0.13, 6.07], time: 92.8, replaces: 51}
  - {start: [14.92, 5.67], goal: [-0.28, 6.47], time: 92.8, replaces: 50}
  - {start: [14.93, 4.06], goal: [0.09, 4.45], time: 93.6, replaces: 52}
  - {start: [14.98, 5.04], goal: [-0.1, 4.88], time: 95.2, replaces: 53}
  - {start: [0.01, 5.14], goal: [13.71, 12.45], time: 99.2, replaces: 54}
  - {start: [0.04, 6.95], goal: [15.25, 5.5], time: 120.8, replaces: 58}
  - {start: [0.31, 5.98], goal: [15.11, 4.82], time: 121.6, replaces: 59}
  - {start: [0.06, 7.68], goal: [15.44, 5.27], time: 128.4, replaces: 61}
  - {start: [0.12, 6.87], goal: [15.43, 4.71], time: 128.4, replaces: 60}
  - {start: [0.1, 5.37], goal: [15.12, 5.04], time: 132, replaces: 64}
  - {start: [14.71, 3.9], goal: [0.14, 4.23], time: 142.4, replaces: 67}
  - {start: [-0.07, 5.24], goal: [15.13, 5.11], time: 150.4, replaces: 68}
  - {start: [15.21, 5.76], goal: [0.06, 4.73], time: 156.4, replaces: 69}
  - {start: [14.9, 5.08], goal: [-0.19, 3.83], time: 156.8, replaces: 70}
  - {start: [-0.18, 6.33], goal: [15.12, 4.41], time: 160, replaces: 71}
  - {start: [-0.15, 4.71], goal: [15.17, 4.46], time: 163.6, replaces: 72}
  - {start: [-0.16, 4.82], goal: [15.25, 4.65], time: 170, replaces: 73}
  - {start: [15.09, 5.68], goal: [-0.09, 5.71], time: 175.2, replaces: 75}
  - {start: [15.05, 5.92], goal: [-0.02, 3.33], time: 178.4, replaces: 77}
  - {start: [15.07, 5.44], goal: [-0.05, 4.83], time: 178.8, replaces: 78}
  - {start: [-0.11, 4.7], goal: [15.11, 4.56], time: 180.4, replaces: 80}
  - {start: [0.29, 3.91], goal: [15.4, 4.08], time: 180.8, replaces: 81}
  - {start: [7.79, 0.42], goal: [15.35, 5.01], time: 182, replaces: 82}
  - {start: [11.21, 0.42], goal: [15.38, 5.84], time: 183.2, replaces: 85}
  - {start: [15.15, 5.39], goal: [0.26, 5.36], time: 191.2, replaces: 86}
  - {start: [14.72, 6.14], goal: [-0.2, 5.91], time: 191.6, replaces: 87}
  - {start: [-0.1, 4.13], goal: [15.08, 5.12], time: 193.2, replaces: 90}
  - {start: [0.14, 4.92], goal: [15.44, 5.61], time: 193.2, replaces: 89}
  - {start: [0.03, 5.04], goal: [15.02, 5.8], time: 194.4, replaces: 93}
  - {start: [0.15, 4.47], goal: [15.13, 5.06], time: 194.8, replaces: 94}
  - {start: [1.15, 0.25], goal: [-0.23, 6.4], time: 205.6, replaces: 97}
  - {start: [14.95, 9.05], goal: [-0, 6.12], time: 208, replaces: 99}
  - {start: [-0.24, 5.75], goal: [15.37, 7.79], time: 211.6, replaces: 101}
  - {start: [-0.07, 4.59], goal: [15.03, 5.2], time: 211.6, replaces: 100}
  - {start: [14.84, 4.32], goal: [-0.11, 6.65], time: 220, replaces: 106}
  - {start: [0.01, 5.58], goal: [15.24, 4.31], time: 222.4, replaces: 107}
  - {start: [14.81, 4.23], goal: [-0.2, 4.87], time: 223.2, replaces: 110}
  - {start: [14.86, 4.55], goal: [-0.19, 5.08], time: 223.2, replaces: 109}
  - {start: [0.05, 4.88], goal: [15.02, 4.87], time: 223.2, replaces: 108}
  - {start: [-0.1, 4.47], goal: [15.56, 5.6], time: 224.4, replaces: 111}
  - {start: [0.16, 4.67], goal: [15.45, 3.96], time: 233.2, replaces: 114}
  - {start: [15.18, 4.36], goal: [0.09, 6.29], time: 245.6, replaces: 120}
  - {start: [14.9, 4.75], goal: [0.09, 6.74], time: 246.8, replaces: 121}
  - {start: [0.16, 8.7], goal: [15.22, 4.81], time: 250, replaces: 122}
  - {start: [0.1, 4.19], goal: [15.15, 3.84], time: 261.2, replaces: 128}
  - {start: [0.24, 5.02], goal: [15.37, 4.82], time: 261.2, replaces: 127}
  - {start: [-0.03, 5.44], goal: [14.96, 8.16], time: 262.8, replaces: 129}
  - {start: [0.19, 8.1], goal: [15.29, 5.45], time: 270.8, replaces: 131}
  - {start: [14.85, 5.76], goal: [-0.34, 4.99], time: 277.2, replaces: 132}
  - {start: [-0.14, 5.94], goal: [15.43, 5.72], time: 278, replaces: 134}
  - {start: [0.08, 5.01], goal: [15.25, 5.29], time: 278, replaces: 133}
  - {start: [0.21, 5.75], goal: [14.99, 5.3], time: 280, replaces: 135}
  - {start: [15.07, 7.89], goal: [0.07, 6.5], time: 281.2, replaces: 136}
  - {start: [0.26, 4.39], goal: [15.05, 4.2], time: 285.6, replaces: 137}
  - {start: [0.31, 4.9], goal: [15.26, 4.7], time: 294, replaces: 141}
  - {start: [-0.14, 5.5], goal: [15.31, 5.62], time: 294.4, replaces: 142}
  - {start: [-0.05, 4.56], goal: [15.33, 5.37], time: 299.2, replaces: 144}
  - {start: [0.21, 5.57], goal: [15.18, 5.98], time: 299.6, replaces: 145}
  - {start: [0.24, 4.19], goal: [15.31, 4.52], time: 300.4, replaces: 147}
  - {start: [15.03, 7.78], goal: [0.13, 6.84], time: 300.8, replaces: 148}
  - {start: [15.16, 4.13], goal: [0.08, 7.11], time: 307.2, replaces: 152}
  - {start: [14.99, 4.88], goal: [0.36, 9.44], time: 307.6, replaces: 153}
  - {start: [15.3, 4.65], goal: [-0.36, 4.16], time: 308.8, replaces: 155}
  - {start: [-0.1, 4.88], goal: [15.15, 4.25], time: 308.8, replaces: 154}
  - {start: [-0.08, 4.63], goal: [15.07, 4.75], time: 311.2, replaces: 157}
  - {start: [0.2, 4.82], goal: [15.19, 4.89], time: 311.2, replaces: 158}
  - {start: [14.98, 4.98], goal: [-0.09, 5.27], time: 316, replaces: 159}
  - {start: [0.15, 4.26], goal: [15.19, 4.6], time: 327.2, replaces: 162}
  - {start: [14.84, 5.94], goal: [-0.11, 6.71], time: 330, replaces: 164}
  - {start: [-0.08, 5.44], goal: [15.5, 5.58], time: 332.4, replaces: 170}
  - {start: [15.05, 7.96], goal: [0.18, 9.65], time: 332.4, replaces: 168}
  - {start: [0.27, 6.45], goal: [15.1, 5.32], time: 339.2, replaces: 173}
  - {start: [14.76, 4.14], goal: [0.01, 5.13], time: 355.2, replaces: 177}
  - {start: [14.69, 4.47], goal: [0.15, 5.6], time: 356, replaces: 178}
  - {start: [0.14, 10.11], goal: [-0.16, 5.15], time: 364.4, replaces: 179}
  - {start: [0.15, 4.08], goal: [15.13, 6.06], time: 368.4, replaces: 181}
delta: 0.05
predictor: {name: cv, model_set: zara2}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, horizon: 4.8, pedestrian_radius: 0.3, max_pedestrian_speed: 2}
crowd:
  source: eth_ucy
  file: zara2/test/crowds_zara02.txt
