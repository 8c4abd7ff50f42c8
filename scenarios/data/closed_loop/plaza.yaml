# plaza: closed-loop episode set generated from plaza.yaml by
#   covnav scenarios generate plaza.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 3.2 .. 575.0 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 85 degrees.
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
  - {start: [-1.02, -1.73], goal: [-4.5, -4], time: 6.04}
  - {start: [5.27, 4.39], goal: [0.65, 2.4], time: 8.37}
  - {start: [0.94, 2.09], goal: [5.34, 2.83], time: 13.35}
  - {start: [1.15, -1.67], goal: [-5.14, 3.36], time: 21.11}
  - {start: [0.23, -2.1], goal: [-4.65, 2.71], time: 22.58}
  - {start: [4.43, 3.58], goal: [0.68, 1.96], time: 29.08}
  - {start: [5.35, 3.71], goal: [1.88, 1.26], time: 36.05}
  - {start: [-5.23, 1.67], goal: [0.91, -1.7], time: 39.88}
  - {start: [5.43, 3.02], goal: [1.66, 1.32], time: 45.22}
  - {start: [-4.57, -3.38], goal: [0.82, 1.97], time: 47.93}
  - {start: [-3.64, -5.01], goal: [2.28, 0.79], time: 54.12}
  - {start: [4.91, 5.06], goal: [-2.54, -0.83], time: 58.92}
  - {start: [-5.3, 4.44], goal: [-0.59, 1.82], time: 63.01}
  - {start: [-5.14, 3.59], goal: [-0.91, 1.79], time: 65.34}
  - {start: [-5.18, 4.57], goal: [-0.86, -1.93], time: 74.56}
  - {start: [-0.98, 1.9], goal: [-4.25, 5.35], time: 75.84}
  - {start: [-1.83, -0.99], goal: [-4.51, -4.09], time: 80.98}
  - {start: [-1.56, -1.6], goal: [-5.23, 5.21], time: 86.88}
  - {start: [5.46, 3.49], goal: [1.72, 1.99], time: 90.22}
  - {start: [-1.2, 1.63], goal: [-4.97, 3.35], time: 97.28}
  - {start: [-3.3, 5.28], goal: [1.13, 1.75], time: 101.76}
  - {start: [-2.08, 0.36], goal: [5.38, -3.97], time: 103.66}
  - {start: [1.08, 1.74], goal: [-4.23, -4.49], time: 110.58}
  - {start: [3.87, 5.45], goal: [-0.07, 2.09], time: 117.34}
  - {start: [2.07, -1.18], goal: [-4.92, 4.72], time: 117.98}
  - {start: [-5.44, -1.06], goal: [-1.79, 0.84], time: 123.39}
  - {start: [4.59, 3.87], goal: [0.59, 1.82], time: 131.5}
  - {start: [5.23, 3.92], goal: [-2.51, -0.87], time: 133.08}
  - {start: [-4.55, 4.89], goal: [1.48, 1.73], time: 137.37}
  - {start: [0.54, -1.88], goal: [3.58, -4.66], time: 143.63}
  - {start: [3.76, 4.56], goal: [1.58, 1.16], time: 146.46}
  - {start: [4.38, -4.94], goal: [-1.9, 0.72], time: 154.85}
  - {start: [-0.38, 2.27], goal: [4.08, 5.48], time: 158.2}
  - {start: [4.69, 3.37], goal: [-2.32, 0.07], time: 160.71}
  - {start: [4.16, -4.86], goal: [2.02, -1.34], time: 168.14}
  - {start: [2.38, -1.57], goal: [4.49, -5.43], time: 172.48}
  - {start: [5.27, 5.22], goal: [1.1, 2.18], time: 176.96}
  - {start: [-3.62, -4.84], goal: [2.16, 1.02], time: 182.97}
  - {start: [-2.84, 5.43], goal: [0.26, 2.05], time: 185.88}
  - {start: [5.47, 2.31], goal: [-1.9, 0.61], time: 191.99}
  - {start: [4.96, 4.46], goal: [-0.61, -1.84], time: 194.8}
  - {start: [1.42, -2.1], goal: [4.14, -5.4], time: 200.73}
  - {start: [-5.48, -3.39], goal: [-0.87, -3.85], time: 203.4}
  - {start: [1.58, 1.08], goal: [-5.36, 4.09], time: 212.08}
  - {start: [0.66, -1.99], goal: [5.25, -2.75], time: 217.11}
  - {start: [-0.27, 2.38], goal: [-5.4, 4.12], time: 220.18}
  - {start: [1.76, 2.09], goal: [4.18, 5.49], time: 223.57}
  - {start: [0.99, -1.84], goal: [4.76, -3.22], time: 228.88}
  - {start: [-4.85, -4.86], goal: [1.08, 2.92], time: 234.72}
  - {start: [-5.42, -0.58], goal: [1.71, -1.12], time: 237.97}
  - {start: [-3.17, 5.45], goal: [0.35, -2.24], time: 245.28}
  - {start: [2.72, 0.22], goal: [-5.36, -3.58], time: 248.71}
  - {start: [-1.59, 1.39], goal: [-3.57, 5.26], time: 255.29}
  - {start: [5.2, 3.7], goal: [-0.5, -2.03], time: 259.76}
  - {start: [4.97, 3.97], goal: [1.9, 0.68], time: 262.23}
  - {start: [-5.26, 3.21], goal: [0.48, -2.53], time: 269.21}
  - {start: [-5.34, 3.88], goal: [-1.5, 2.08], time: 271.83}
  - {start: [-5.17, -4.82], goal: [2.37, 1.64], time: 275.58}
  - {start: [5.46, 3.96], goal: [1.55, 1.64], time: 280.4}
  - {start: [-5.14, 3.63], goal: [1.16, -2.62], time: 288.8}
  - {start: [-2.27, -4.67], goal: [-5.38, -2.14], time: 292.44}
  - {start: [3.84, -5.33], goal: [-0.44, 2.58], time: 295.61}
  - {start: [-2.12, -5.49], goal: [-1.52, -1.19], time: 303.29}
  - {start: [-4.66, -4.89], goal: [2.41, 1.47], time: 304.32}
  - {start: [-1.83, 0.68], goal: [-5.16, 5.17], time: 312.76}
  - {start: [5.42, 4.18], goal: [1.15, 2.15], time: 316.26}
  - {start: [-1.05, 1.73], goal: [5.43, 4.41], time: 318.31}
  - {start: [-2.13, -0.32], goal: [3.32, 4.79], time: 323.61}
  - {start: [-5.26, 4.59], goal: [-2.09, 0.7], time: 328.06}
  - {start: [-0.5, 2.14], goal: [4.26, -4.29], time: 336.42}
  - {start: [1.77, 1.46], goal: [-3.5, -5.14], time: 341.38}
  - {start: [-5.14, 3.66], goal: [2.44, -0.64], time: 345.21}
  - {start: [-5.37, 3.54], goal: [-1.88, 1.11], time: 347.47}
  - {start: [4, -3.99], goal: [0.55, -1.93], time: 352.88}
  - {start: [-1.81, 0.72], goal: [-4.79, 5.31], time: 357.67}
  - {start: [-1.19, 2.12], goal: [-5.39, 3.91], time: 362.51}
  - {start: [2.3, 1.02], goal: [5.3, 5.34], time: 366.81}
  - {start: [5.33, 4.05], goal: [1.58, 1.71], time: 372.12}
  - {start: [3.9, 4.77], goal: [-0.3, -2.45], time: 377.84}
  - {start: [-5.2, 4.36], goal: [-0.13, 2.48], time: 382.29}
  - {start: [-2.16, 1.22], goal: [-5.39, 3.98], time: 387.68}
  - {start: [-2.57, -5.48], goal: [0.23, -2.36], time: 389.8}
  - {start: [-3.74, 5.27], goal: [-1.68, 1.05], time: 395.77}
  - {start: [0.72, 2.16], goal: [-4.63, -3.83], time: 402.88}
  - {start: [-5.11, 2.22], goal: [-1.66, -1.01], time: 403.8}
  - {start: [4.21, 5.3], goal: [-1.63, -1.17], time: 408.76}
  - {start: [-3.35, -5.29], goal: [0.99, 1.98], time: 417.52}
  - {start: [4.74, 4.29], goal: [1.99, 0.66], time: 421.54}
  - {start: [1.38, 1.75], goal: [4.65, 5.42], time: 423.9}
  - {start: [5.14, -3.79], goal: [2.03, -1.17], time: 428.81}
  - {start: [-1.96, -0.85], goal: [-5.31, 1.44], time: 433.33}
  - {start: [0.58, 1.89], goal: [4.65, 5.2], time: 438.75}
  - {start: [1.37, -2.31], goal: [5.49, -3.89], time: 443.05}
  - {start: [-4.89, -3.96], goal: [-1.52, -1.54], time: 450.07}
  - {start: [5.06, -3.67], goal: [1.05, -2.35], time: 451.99}
  - {start: [1.68, -1.38], goal: [-1.68, 5.45], time: 458.32}
  - {start: [-5.29, 4.27], goal: [-2.22, -0.33], time: 462.46}
  - {start: [0.98, 1.68], goal: [-1.11, 5.28], time: 467.78}
  - {start: [1.5, 2.76], goal: [5.43, 4.37], time: 474.1}
  - {start: [-3.17, -5.41], goal: [2.26, 1.29], time: 475.67}
  - {start: [4.35, 4.19], goal: [-1.09, -1.77], time: 484.4}
  - {start: [-5.39, 3.28], goal: [-2.08, 1], time: 489.15}
  - {start: [0.74, 2.77], goal: [4.14, 5.43], time: 492.36}
  - {start: [4.23, 5.03], goal: [-0.14, -2.24], time: 497.28}
  - {start: [-5.45, 3.02], goal: [-1.37, 1.58], time: 500.07}
  - {start: [-5.37, 4.89], goal: [-1.87, 0.93], time: 507.73}
  - {start: [1.71, -1.34], goal: [-4.8, 5.13], time: 509.87}
  - {start: [-1.88, -0.67], goal: [-5.49, -3.11], time: 513.42}
  - {start: [1.58, 1.72], goal: [5.45, 4.14], time: 520.65}
  - {start: [3.64, 5.44], goal: [1.67, 1.26], time: 524.1}
  - {start: [0.89, -1.75], goal: [3.77, -4.88], time: 527.83}
  - {start: [0.84, -1.71], goal: [-5.06, 1.58], time: 532.35}
  - {start: [3.49, 4.78], goal: [0.51, 1.91], time: 538.2}
  - {start: [4.37, -5.45], goal: [1.3, -2.3], time: 544.89}
  - {start: [-5.18, 2.94], goal: [-1.62, -1.19], time: 549.67}
  - {start: [-5.39, 4.53], goal: [-2.32, 1.1], time: 552.35}
  - {start: [4.59, -4.63], goal: [-1.3, 2.06], time: 556.87}
  - {start: [-5.49, 4.21], goal: [-2.01, 1.52], time: 562.76}
  - {start: [0.73, -2.3], goal: [4.11, -5.36], time: 567.04}
  - {start: [-2.39, 0.43], goal: [-4.82, 5.4], time: 574.69}
delta: 0.05
predictor: {name: cv, model_set: all5}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd: {source: synthetic, pattern: plaza, pedestrians: 20, seed: 11, duration: 600}
