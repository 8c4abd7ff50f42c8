# crossing_streams: closed-loop episode set generated from crossing.yaml by
#   covnav scenarios generate crossing.yaml --episodes 120 --seed 1
# 120 closed-loop episodes (covnav scenarios generate, seed 1), start times 3.2 .. 575.0 s on the crowd's real clock, one per time slot; each crosses the local pedestrian flow
# (perpendicular to it within 29 degrees) over 4.0 .. 10.0 m and meets >= 2 pedestrians within 2.0 m of its line; dominant flow axis 1 degrees.
# Synthetic crowd simulated for 600 s; the template's obstacles.
# Do not edit by hand: regenerate (docs/closed_loop.md).
covnav_scenario: 1
name: crossing_streams
map:
  bounds: {min: [-8, -6], max: [8, 6]}
  obstacles:
    - segment: {a: [-8, -6], b: [-3.8, -6], thickness: 0.2}
    - segment: {a: [3.8, -6], b: [8, -6], thickness: 0.2}
    - segment: {a: [-8, 6], b: [-3.8, 6], thickness: 0.2}
    - segment: {a: [3.8, 6], b: [8, 6], thickness: 0.2}
    - circle: {center: [3.5, 3], radius: 0.5}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [-3.77, 4.47], goal: [-2.78, 0.32], time: 3.63}
  - {start: [4.26, -1.69], goal: [4.9, 3.97], time: 10.81}
  - {start: [4.68, 2.63], goal: [4.94, -1.45], time: 16.52}
  - {start: [4.88, -4.46], goal: [-4, -1.15], time: 17.9}
  - {start: [-5.82, 4.09], goal: [-5.58, -1.38], time: 25.9}
  - {start: [2.7, 2.38], goal: [-3.06, 3.25], time: 28.13}
  - {start: [0.78, -3.67], goal: [2.76, 2.15], time: 34.96}
  - {start: [4.46, 3.54], goal: [-2.56, 3.81], time: 37.28}
  - {start: [0.27, -3.77], goal: [-2.08, 4.19], time: 43.27}
  - {start: [2.94, -2.89], goal: [-6.29, -4], time: 46.35}
  - {start: [3.43, -1.26], goal: [-1.31, -1.93], time: 52.91}
  - {start: [1.95, 2.63], goal: [2.05, -3.07], time: 57.34}
  - {start: [0.46, -2.55], goal: [1.93, 4.31], time: 62.84}
  - {start: [2.03, 3.86], goal: [2.78, -1.14], time: 67.46}
  - {start: [3.53, -2.03], goal: [-0.7, -2.71], time: 71.21}
  - {start: [-2.05, -1.7], goal: [2.09, -3.48], time: 76.63}
  - {start: [-0.21, 4.35], goal: [1.88, -1.85], time: 83.97}
  - {start: [-1.81, 4.48], goal: [4.97, 4.19], time: 87.73}
  - {start: [-6.33, -2.15], goal: [-4.92, 3.23], time: 91.24}
  - {start: [0.18, -2.52], goal: [2.08, 3.72], time: 97.19}
  - {start: [-5.83, -3.41], goal: [-6.3, 4.26], time: 101.64}
  - {start: [6.36, -3.44], goal: [-1.43, -1.85], time: 107.77}
  - {start: [4.14, 4.25], goal: [4.92, -0.54], time: 109.75}
  - {start: [-4.03, -3.79], goal: [-2.65, 1.35], time: 115.98}
  - {start: [1.49, 2.67], goal: [5.01, -4.36], time: 119.18}
  - {start: [5.27, 1.66], goal: [3.06, -4.18], time: 122.76}
  - {start: [3.72, 4.2], goal: [4.99, -3.19], time: 131.81}
  - {start: [0.42, 3.91], goal: [0.1, -4.49], time: 135.41}
  - {start: [0.78, -3.1], goal: [0.96, 1.83], time: 138.56}
  - {start: [5.75, 4.24], goal: [-1.4, 2.83], time: 141.46}
  - {start: [-4.15, -4.22], goal: [-3.12, 1.82], time: 147.66}
  - {start: [-6.27, 4.11], goal: [-5.75, -3.46], time: 153.14}
  - {start: [-1.5, -2.77], goal: [-1.7, 3.36], time: 158.98}
  - {start: [-4.7, 2.78], goal: [-3.11, -4.12], time: 162.97}
  - {start: [-0.25, -2.58], goal: [1.78, 1.1], time: 168.72}
  - {start: [5.12, -4.08], goal: [-0.26, -4.19], time: 172.26}
  - {start: [-3.71, -2.87], goal: [-4.33, 2.54], time: 178.5}
  - {start: [-2.05, 2.68], goal: [-2.67, -2.96], time: 183.42}
  - {start: [-1.99, -3.79], goal: [5.08, 0.01], time: 184.97}
  - {start: [-4.59, -4.37], goal: [2.82, -1.53], time: 190.03}
  - {start: [2.41, 4.49], goal: [1.72, -0.49], time: 196.86}
  - {start: [-5.83, 3.3], goal: [-5.69, -1.8], time: 201.53}
  - {start: [-0.91, -1.6], goal: [-0.57, 3.43], time: 204.89}
  - {start: [3.75, -2.93], goal: [3.59, 4.24], time: 210.98}
  - {start: [0.33, -3.76], goal: [-2.8, 2.52], time: 215.52}
  - {start: [-0.83, 4.26], goal: [-3.87, -0.38], time: 217.95}
  - {start: [2.75, 3.8], goal: [-4.2, 3.81], time: 222.89}
  - {start: [0.93, 3.75], goal: [2.82, -0.05], time: 229.81}
  - {start: [1.42, -4.36], goal: [-1.62, 2.94], time: 233.69}
  - {start: [-2.9, 4.46], goal: [-0.65, -1.91], time: 241.36}
  - {start: [3.65, -3.94], goal: [3.18, 0.51], time: 245.17}
  - {start: [1.97, 3.12], goal: [0.44, -0.91], time: 250.95}
  - {start: [-2.48, 4.26], goal: [-4.03, -0.96], time: 252.53}
  - {start: [-4.86, 2.04], goal: [4.34, 4.06], time: 260.44}
  - {start: [-2.67, -4.32], goal: [4.45, -0.77], time: 263.03}
  - {start: [1.99, 2.55], goal: [-1.08, -3.43], time: 266.15}
  - {start: [3.72, -4.36], goal: [4.03, 4.39], time: 271.53}
  - {start: [-2.58, -1.51], goal: [-1.78, 4.35], time: 276.41}
  - {start: [-5.38, -2.34], goal: [-4.79, 4.14], time: 280.33}
  - {start: [-3.6, -1.77], goal: [-5.71, 3.29], time: 285.96}
  - {start: [2.15, -2.86], goal: [-0.53, 2.59], time: 291.63}
  - {start: [0.93, 3.8], goal: [2, -1.68], time: 293.9}
  - {start: [-2.08, 2.23], goal: [2.37, 3.21], time: 302.7}
  - {start: [-5.85, 2], goal: [-3.49, -4.1], time: 307.56}
  - {start: [-3.74, 1.59], goal: [5.25, 4.4], time: 312.23}
  - {start: [-2.72, -2.29], goal: [-3.14, 4.27], time: 314.2}
  - {start: [-5.55, 4.25], goal: [-3.86, -2.36], time: 319.23}
  - {start: [3.53, 1.98], goal: [0.73, -3.46], time: 326.06}
  - {start: [2.93, 2.18], goal: [0.62, -4.09], time: 330.11}
  - {start: [3.95, 4.34], goal: [-1.18, 2.09], time: 336.02}
  - {start: [-6.27, 3.17], goal: [-6.28, -2.27], time: 340.02}
  - {start: [-5.64, 4.37], goal: [-6.15, -2.45], time: 342.97}
  - {start: [1.63, -3.1], goal: [1.74, 3.47], time: 347.63}
  - {start: [-2.31, -3.72], goal: [3.24, -1.66], time: 354.06}
  - {start: [-0.53, 3.66], goal: [1.25, -4.07], time: 357.64}
  - {start: [-0.46, -3.11], goal: [0.6, 1.74], time: 364.53}
  - {start: [2.93, -3.66], goal: [1.77, 0.25], time: 369.22}
  - {start: [-2.94, -4.29], goal: [-1.75, 0.99], time: 372.11}
  - {start: [-5.2, -3.21], goal: [-4.74, 4.34], time: 377.45}
  - {start: [-5.13, -1.85], goal: [-4.64, 4.4], time: 383.28}
  - {start: [-3.99, 4.36], goal: [-1.6, -1.02], time: 386.94}
  - {start: [2.41, 4.43], goal: [3.21, -0.17], time: 390.1}
  - {start: [-2.99, -3.84], goal: [-5.33, 4.43], time: 396.16}
  - {start: [5.06, 3.06], goal: [-4.54, 0.49], time: 401.13}
  - {start: [-3.25, -4.36], goal: [-0.69, 3.28], time: 404.94}
  - {start: [-3.88, -2.28], goal: [3.92, -4.43], time: 408.36}
  - {start: [3.33, -4.11], goal: [2.93, 1.59], time: 417.4}
  - {start: [0.64, 1.8], goal: [1.54, -3.86], time: 420.91}
  - {start: [-3.18, -2.65], goal: [6.15, -0.96], time: 425.21}
  - {start: [-3.6, -1.51], goal: [-1.35, 4.19], time: 428.26}
  - {start: [-6.41, 3.8], goal: [-5.05, -4.13], time: 432.95}
  - {start: [1.22, -4.33], goal: [-1.2, 2.11], time: 437.38}
  - {start: [5.13, -3.08], goal: [4.11, 2.32], time: 445.32}
  - {start: [-2.05, 3.27], goal: [4.29, -0.21], time: 449.13}
  - {start: [-5.12, 3.28], goal: [-5.19, -3.72], time: 455.01}
  - {start: [-4.51, -4.31], goal: [-3.29, -0.26], time: 457.76}
  - {start: [0.97, 1.88], goal: [0.43, -4.29], time: 463.5}
  - {start: [-3.79, 4.31], goal: [-4.99, -0.6], time: 469.54}
  - {start: [2.76, 1.28], goal: [-2.91, 3.62], time: 474.88}
  - {start: [0.52, -1.84], goal: [2.48, 3.38], time: 478.22}
  - {start: [-5.08, -3.55], goal: [3.1, -0.44], time: 481.08}
  - {start: [0.4, 3.16], goal: [-3.43, -4.16], time: 485.95}
  - {start: [0.46, -3.48], goal: [-0.98, 1.69], time: 493.98}
  - {start: [-3.75, 3.62], goal: [-6.38, -1], time: 498.63}
  - {start: [-5.24, -1.56], goal: [-4.39, 2.79], time: 500.47}
  - {start: [3.81, -2.2], goal: [6.46, 3.75], time: 506.35}
  - {start: [-1.14, -4.4], goal: [0.5, 2.49], time: 509.25}
  - {start: [3.9, -1.77], goal: [5.01, 4.4], time: 516.66}
  - {start: [-4.92, 4.08], goal: [2.49, 3.29], time: 517.88}
  - {start: [-4.95, 3.81], goal: [-2.7, -1.68], time: 526.89}
  - {start: [2.5, 4], goal: [2.85, -3.43], time: 530.17}
  - {start: [-3.96, -4.42], goal: [2.08, -2.8], time: 535.2}
  - {start: [2.11, -3.97], goal: [5.87, 4.29], time: 541.35}
  - {start: [6.41, -3.59], goal: [3.67, 1.6], time: 543.34}
  - {start: [1, 3.6], goal: [3.11, -1.23], time: 547.36}
  - {start: [-1.03, 4.43], goal: [-2.84, -3.07], time: 551.33}
  - {start: [-4.84, -0.98], goal: [2.4, -4.36], time: 560.25}
  - {start: [-5.66, -2.41], goal: [-6.46, 1.8], time: 562.11}
  - {start: [3.84, -2.93], goal: [2.36, 2.57], time: 568.68}
  - {start: [-3.67, -3.24], goal: [-1.12, 3.26], time: 574.51}
delta: 0.05
predictor: {name: cv, model_set: all5}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd: {source: synthetic, pattern: crossing, pedestrians: 16, seed: 7, duration: 600, entry: outside}
