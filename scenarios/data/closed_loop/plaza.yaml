# plaza: closed-loop episode set generated from plaza.yaml by
#   covnav scenarios generate plaza.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 3.2 .. 575.0 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 97 degrees.
# Synthetic crowd simulated for 600 s; the template's obstacles.
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: plaza
map:
  bounds: {min: [-7, -7], max: [7, 7]}
  obstacles:
    - circle: {center: [0, 0], radius: 1.5}
    - box: {center: [-4, 4], half_extents: [0.6, 0.6], yaw: 0.4}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [5.48, -4.14], goal: [1.73, -1.92], time: 5.56}
  - {start: [-2.4, -0.02], goal: [4.84, 4.31], time: 11.13}
  - {start: [-0.16, -2.74], goal: [-3.99, -5.32], time: 15.08}
  - {start: [-2.29, -0.67], goal: [-5.4, -5.2], time: 17.76}
  - {start: [-4.9, -4.65], goal: [-0.91, -1.85], time: 25.39}
  - {start: [-0.15, -4.49], goal: [-5.4, -5.07], time: 30.48}
  - {start: [-4.63, 5.49], goal: [3.35, 4.58], time: 32.55}
  - {start: [-4.96, 4.98], goal: [-0.32, 2.76], time: 40.11}
  - {start: [-2.11, -0.61], goal: [-5.26, -3.68], time: 44.59}
  - {start: [3.18, 4.84], goal: [-2.18, 4.08], time: 48.09}
  - {start: [-5.41, -4.68], goal: [0.25, -4.36], time: 54.17}
  - {start: [-4.59, 5.46], goal: [-0.03, 4.63], time: 60.03}
  - {start: [-1.25, -1.95], goal: [-5.39, 5.25], time: 63.09}
  - {start: [2, -0.24], goal: [-3.59, 5.19], time: 65.79}
  - {start: [-2.86, 4.32], goal: [2.05, 5.27], time: 72.76}
  - {start: [-2.08, 5.43], goal: [1.76, 3.4], time: 74.79}
  - {start: [-2.66, 3.31], goal: [2.24, 5.28], time: 80.39}
  - {start: [-2.85, -1.81], goal: [-4.55, -5.47], time: 85.15}
  - {start: [-1.61, 1.2], goal: [5.34, 0.96], time: 92.68}
  - {start: [-1.58, 1.31], goal: [5.31, 0.85], time: 96.33}
  - {start: [0.71, 2.27], goal: [-5.38, -4.75], time: 101.7}
  - {start: [5.47, -4.42], goal: [2.43, 1.74], time: 105.29}
  - {start: [-5.4, 4.06], goal: [-1.3, 1.78], time: 111.68}
  - {start: [-5.21, 4.14], goal: [-1.28, 1.81], time: 116.01}
  - {start: [-2.86, -5.41], goal: [0.56, -2.28], time: 122.12}
  - {start: [-5.04, -5.34], goal: [-1.17, -1.74], time: 122.91}
  - {start: [-2.01, 0.35], goal: [5.11, 2.65], time: 129.3}
  - {start: [5.32, -4.54], goal: [0.83, -3.37], time: 133.81}
  - {start: [0.29, 4.82], goal: [-5.32, 5.34], time: 136.92}
  - {start: [1.14, -1.59], goal: [4.56, -4.48], time: 142.25}
  - {start: [4.6, 1.33], goal: [5.37, -3.43], time: 146.66}
  - {start: [-5.12, -3.46], goal: [1.82, 0.79], time: 153.75}
  - {start: [0.82, 1.75], goal: [2.98, 5.32], time: 160.17}
  - {start: [4.89, 5.35], goal: [1.78, 2.58], time: 161.7}
  - {start: [-5.48, 3.82], goal: [3.04, 4.81], time: 167.07}
  - {start: [1.59, 4.9], goal: [-2.79, 5.31], time: 170.26}
  - {start: [5.47, 5.02], goal: [-1.09, 3.91], time: 175.09}
  - {start: [4.98, -1.96], goal: [5.47, 2.13], time: 180.75}
  - {start: [2.32, 0.89], goal: [4.99, -4.04], time: 185.38}
  - {start: [5.39, -4.12], goal: [2.86, -0.41], time: 189.49}
  - {start: [2, 0.71], goal: [-5.29, 2.03], time: 195.76}
  - {start: [-3.47, 5.21], goal: [0.5, 3.65], time: 201.56}
  - {start: [1.97, 0.91], goal: [-2.87, 4.19], time: 207.63}
  - {start: [3.97, 5.34], goal: [1.88, 0.67], time: 211.37}
  - {start: [4.8, -4.83], goal: [4.17, 2.77], time: 214.23}
  - {start: [-1.61, -4.07], goal: [3.91, -5.42], time: 219.59}
  - {start: [2.4, -0.66], goal: [5.41, 5.18], time: 224.02}
  - {start: [0.49, -2.01], goal: [4.79, -3.67], time: 228.33}
  - {start: [-0.22, 2.96], goal: [3.38, 5.43], time: 235.17}
  - {start: [-3.79, 0.21], goal: [-5.46, 3.93], time: 240.45}
  - {start: [-1.29, 1.6], goal: [4.75, -4.47], time: 242.12}
  - {start: [1.41, 4.75], goal: [-5.32, 4.51], time: 247.99}
  - {start: [1.23, 3.59], goal: [-2.9, 4.42], time: 251.23}
  - {start: [-0.27, -4.05], goal: [-5.29, -4.56], time: 257.25}
  - {start: [0.97, 2.04], goal: [-4.84, -3.94], time: 262.69}
  - {start: [5.21, -5.4], goal: [-1.98, -5.43], time: 269.43}
  - {start: [-5.26, -5.2], goal: [-0.44, -3.76], time: 272.18}
  - {start: [-3.52, -4.74], goal: [4.03, -4.97], time: 274.93}
  - {start: [-3.84, -5.14], goal: [1.32, 1.6], time: 280.76}
  - {start: [1.61, -1.06], goal: [5.21, -2.88], time: 288.63}
  - {start: [5.21, 3.84], goal: [1.55, 1.26], time: 291.6}
  - {start: [4.41, 5.35], goal: [-0.51, 2.57], time: 294.7}
  - {start: [3.41, 5.44], goal: [0.76, 1.89], time: 300.48}
  - {start: [2.37, 0.22], goal: [4.51, -5.22], time: 305.89}
  - {start: [-5.13, 5.14], goal: [3.93, 1.58], time: 311.59}
  - {start: [2.28, 5.48], goal: [-2.43, 3.51], time: 315.75}
  - {start: [1.1, -1.66], goal: [-5.26, 0.76], time: 317.99}
  - {start: [-5.11, 3.85], goal: [-0.11, 3.17], time: 323.11}
  - {start: [-1.58, -1.12], goal: [-5.06, -5.1], time: 328.29}
  - {start: [-3.29, 5.43], goal: [3.3, 3.82], time: 334.3}
  - {start: [5.39, -0.53], goal: [-1.67, -0.94], time: 340.31}
  - {start: [-5.29, -4.13], goal: [-3.14, 0.42], time: 343.51}
  - {start: [2.22, 2.29], goal: [-5.42, 3.91], time: 347.6}
  - {start: [1.55, 1.43], goal: [4.76, 4.88], time: 353.66}
  - {start: [-0.83, 3.36], goal: [-4.83, 5.42], time: 357.77}
  - {start: [3.88, 5.48], goal: [-0.48, 3.13], time: 363.02}
  - {start: [3.73, 4.4], goal: [-0.33, 4.22], time: 365.8}
  - {start: [-0.61, 1.84], goal: [-5.27, 4.39], time: 370.51}
  - {start: [-2.36, 0.91], goal: [-5.45, -3.59], time: 375.71}
  - {start: [-3.12, 5.44], goal: [2.3, 1.91], time: 379.98}
  - {start: [3.54, 5.46], goal: [-2.09, 4.07], time: 385.45}
  - {start: [-5.35, 3.76], goal: [1.14, 3.42], time: 391.83}
  - {start: [-2.18, 4.71], goal: [2.25, 3.99], time: 395.43}
  - {start: [-4.81, 4.85], goal: [-1.25, -1.71], time: 401.74}
  - {start: [-0.65, 1.93], goal: [-5.39, 4.23], time: 403.78}
  - {start: [-0.92, 1.71], goal: [3.42, -5.18], time: 409.13}
  - {start: [4.41, -0.83], goal: [5.25, 3.69], time: 415.48}
  - {start: [-5.44, 3.85], goal: [-0.6, 2.29], time: 419.91}
  - {start: [-5.28, -4.83], goal: [-1.21, -3.61], time: 423.68}
  - {start: [-2.01, -0.11], goal: [-5.37, -4.96], time: 429.78}
  - {start: [-4.88, -4.65], goal: [-2.08, 1], time: 433.87}
  - {start: [-1.39, -2.3], goal: [-5.41, -3.8], time: 438.82}
  - {start: [3.47, 0.98], goal: [5.08, -3.44], time: 443.49}
  - {start: [-5.18, -5.42], goal: [1.96, -2.44], time: 450.3}
  - {start: [-4.93, 5.19], goal: [2.75, 3.51], time: 452.36}
  - {start: [2.1, -1.47], goal: [5.25, -5.37], time: 458.51}
  - {start: [-5.33, 3.81], goal: [0.5, 3.8], time: 460.75}
  - {start: [4.35, -5.03], goal: [1.89, -0.62], time: 467.26}
  - {start: [-2.82, 0.44], goal: [-4.88, -5.44], time: 472.33}
  - {start: [0.59, 2.03], goal: [4.5, 3.69], time: 476.41}
  - {start: [-0.79, -3.78], goal: [3.08, -5.49], time: 483.6}
  - {start: [4.28, -5.37], goal: [2.49, -1.79], time: 487.8}
  - {start: [3.25, 5.14], goal: [-2.46, 2.95], time: 490.62}
  - {start: [4.56, 4.18], goal: [-2.33, 0.95], time: 496.34}
  - {start: [-5.27, 3.47], goal: [-1.62, 1.35], time: 501.33}
  - {start: [0.2, 2.04], goal: [-4.61, 5.07], time: 503.97}
  - {start: [3.92, 5.34], goal: [-0.22, 2.09], time: 508.38}
  - {start: [-3.66, -5.08], goal: [-1.59, -1.36], time: 513.17}
  - {start: [2.96, -0.03], goal: [4.36, -5.02], time: 520.2}
  - {start: [4.03, 5.15], goal: [-1.98, 2.62], time: 526.39}
  - {start: [-5.47, 2.91], goal: [-1.09, 2.65], time: 530.53}
  - {start: [-0.02, -2.48], goal: [4.73, -5.46], time: 533.82}
  - {start: [3.71, 0.54], goal: [5.48, -3.11], time: 537.29}
  - {start: [5.01, -4.69], goal: [1.48, -1.55], time: 543.08}
  - {start: [3.71, 0.48], goal: [5.05, 5.47], time: 549.56}
  - {start: [-0.48, 3.09], goal: [3.97, 4.25], time: 555.72}
  - {start: [-3.36, -5.49], goal: [1.43, -4.57], time: 558.62}
  - {start: [5.08, -1.79], goal: [5.12, 2.67], time: 563.53}
  - {start: [-3.24, -4.73], goal: [0.68, -2.3], time: 568.01}
  - {start: [-0.56, 3.22], goal: [4.12, 4.95], time: 574.65}
delta: 0.05
predictor: {name: cv, model_set: all5}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd: {source: synthetic, pattern: plaza, pedestrians: 20, seed: 11, duration: 600, entry: outside}
