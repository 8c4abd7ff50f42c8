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
    - segment: {a: [-8, -6], b: [8, -6], thickness: 0.2}
    - segment: {a: [-8, 6], b: [8, 6], thickness: 0.2}
    - circle: {center: [3.5, 3], radius: 0.5}
robot: {model: unicycle, radius: 0.3, max_speed: 1.2, max_accel: 1, max_yaw_rate: 1.5}
episodes:
  - {start: [-0.59, -3.92], goal: [-2.83, 2.19], time: 3.63}
  - {start: [3.01, -2.42], goal: [-2.33, -4.16], time: 9.16}
  - {start: [1.89, 3.33], goal: [-4.98, 1.77], time: 16.95}
  - {start: [-5.71, -0.69], goal: [-5.81, 3.4], time: 21.29}
  - {start: [1.15, -2.78], goal: [3.68, 4.46], time: 22.66}
  - {start: [1.02, -4.35], goal: [4.43, 0.82], time: 29.77}
  - {start: [0.76, -4.46], goal: [-3.66, -4.16], time: 35.43}
  - {start: [-3.56, 2.29], goal: [2.44, 2.78], time: 41.14}
  - {start: [5.85, -2.64], goal: [4.48, 2.01], time: 43.68}
  - {start: [-6.47, 3.84], goal: [-5.34, -0.91], time: 49.13}
  - {start: [-2.98, 3.6], goal: [-5.79, -2.21], time: 52.13}
  - {start: [-4.58, 3.94], goal: [-4.29, -0.66], time: 59.04}
  - {start: [4.12, -2.99], goal: [-3.72, -1.47], time: 61.49}
  - {start: [-3.47, -2.39], goal: [1.09, -4.39], time: 68.31}
  - {start: [-0.44, 4.22], goal: [-0.63, -2.81], time: 70.63}
  - {start: [-2.03, 2.55], goal: [6.14, 4.04], time: 76.63}
  - {start: [2.13, 2.86], goal: [3.52, -3.77], time: 79.7}
  - {start: [5.88, -2.71], goal: [6.48, 1.9], time: 87.34}
  - {start: [-2.65, -4.43], goal: [-2.8, 1.15], time: 91.18}
  - {start: [-4.71, 2.59], goal: [-4.51, -4.44], time: 95.46}
  - {start: [-2.7, -4.31], goal: [4.74, -3.58], time: 99.5}
  - {start: [-5.41, 2.08], goal: [2.16, 3.37], time: 104.26}
  - {start: [0.1, -4.48], goal: [2.78, 1.03], time: 108.33}
  - {start: [-5.97, -2.45], goal: [-6.48, 2.82], time: 117.33}
  - {start: [-3.46, -2.35], goal: [-3.8, 4.21], time: 119.7}
  - {start: [-2.41, -0.97], goal: [-4.4, 4.39], time: 125.59}
  - {start: [-4.11, 3.19], goal: [0.77, 3.16], time: 130.22}
  - {start: [-1.94, -2.17], goal: [4.49, -2.47], time: 134.58}
  - {start: [-0.1, -4.43], goal: [4.09, -0.16], time: 138.84}
  - {start: [5.03, -4.47], goal: [4.88, -0.39], time: 144.52}
  - {start: [-3.8, -4.48], goal: [2.85, -4.01], time: 147.87}
  - {start: [-2.41, 3.87], goal: [0.73, -4.48], time: 152.82}
  - {start: [1.01, -4.11], goal: [3.9, 0.59], time: 156.3}
  - {start: [5.3, -4.45], goal: [-2.25, -2.97], time: 164.85}
  - {start: [-4.39, -3.97], goal: [-1.64, 4.21], time: 168.53}
  - {start: [5.51, 4.15], goal: [-1.91, 1.56], time: 171.6}
  - {start: [-0.66, -3.41], goal: [1.4, 3.21], time: 175.17}
  - {start: [-6, 4.35], goal: [-3.9, -1.14], time: 181.56}
  - {start: [3.13, -2.11], goal: [-3.4, -3.16], time: 187.93}
  - {start: [-3.34, 3.97], goal: [-3.43, -2.1], time: 192.77}
  - {start: [4.35, 1.65], goal: [-2.13, 2.12], time: 196.19}
  - {start: [2.95, -3.09], goal: [2.93, 3.96], time: 201.92}
  - {start: [5.03, -3.36], goal: [-1.94, -2.6], time: 204.07}
  - {start: [-6.46, -2.32], goal: [-4.94, 2.17], time: 210.78}
  - {start: [-5.42, 2.8], goal: [-6.45, -3.92], time: 214.37}
  - {start: [-4.94, 3.41], goal: [-1.24, -4.16], time: 221.31}
  - {start: [5.58, 4.35], goal: [6.29, -3.81], time: 222.82}
  - {start: [-3.24, -2.45], goal: [-3.33, 3.68], time: 230.45}
  - {start: [4.15, -2.67], goal: [0.78, 3.86], time: 234.47}
  - {start: [-2.13, -2.54], goal: [3.24, -1.76], time: 240.7}
  - {start: [6.47, -3.58], goal: [-2.47, -3.82], time: 245.07}
  - {start: [1.7, -4.35], goal: [-1.37, 1.74], time: 247.28}
  - {start: [-3.81, 3.22], goal: [-5.92, -4.49], time: 254.81}
  - {start: [-0.05, 2.9], goal: [-5.67, 4.25], time: 258.2}
  - {start: [-3.73, 3.64], goal: [0.35, 3.24], time: 264.28}
  - {start: [0.5, -1.89], goal: [0.03, 2.93], time: 267.29}
  - {start: [-0.27, 4.15], goal: [0.54, -3.83], time: 270.74}
  - {start: [-5.3, -2.44], goal: [4.42, -1.23], time: 275.8}
  - {start: [-2.36, 3.46], goal: [-1.08, -3.01], time: 280.77}
  - {start: [6.15, -1.92], goal: [5.72, 3.15], time: 287.3}
  - {start: [-1.98, -3.36], goal: [-4.91, 2.92], time: 290.13}
  - {start: [-1.8, 2.97], goal: [2.43, 2.89], time: 296.75}
  - {start: [-4.7, -2.67], goal: [3.87, -2.27], time: 298.85}
  - {start: [0.06, -1.77], goal: [-1.77, 4.28], time: 306.06}
  - {start: [-3.55, 4.45], goal: [0.67, -4.4], time: 309.19}
  - {start: [2.41, 1.8], goal: [1.12, -2], time: 314}
  - {start: [-3.42, 1.47], goal: [-0.29, -3.9], time: 318.12}
  - {start: [0.97, 4.29], goal: [-3.69, -1.73], time: 322.78}
  - {start: [-4.4, 3.88], goal: [-4.66, -3.83], time: 327.72}
  - {start: [4.47, 4.11], goal: [-3.05, 1.65], time: 333.75}
  - {start: [-0.99, 2.13], goal: [3.48, 1.94], time: 340.47}
  - {start: [-3.74, -1.73], goal: [0.17, 4.25], time: 345.96}
  - {start: [-2.1, -2.58], goal: [0.69, 4.48], time: 347}
  - {start: [3.92, 4.45], goal: [1.45, -4.35], time: 352.06}
  - {start: [4.52, -2.88], goal: [1.17, 4.29], time: 359.45}
  - {start: [3.4, -4.41], goal: [1.27, 2.18], time: 361.56}
  - {start: [-0.05, 3.13], goal: [1.84, -4.26], time: 370.03}
  - {start: [-1.61, -2.51], goal: [-4.24, 4.15], time: 372.63}
  - {start: [-1.43, -2.9], goal: [-1.13, 3.48], time: 376.36}
  - {start: [-1.6, 2.99], goal: [-2.89, -2.45], time: 380.24}
  - {start: [4.87, -2.97], goal: [2.67, 2.06], time: 386.02}
  - {start: [4.67, -4.22], goal: [2.01, 1.23], time: 391.69}
  - {start: [-4.65, 0.76], goal: [0.37, 4.39], time: 393.97}
  - {start: [2.88, -4.48], goal: [1.9, 1.7], time: 402.76}
  - {start: [-2.23, 2.33], goal: [-2.77, -2.37], time: 403.69}
  - {start: [3.06, 4.32], goal: [-3.08, 2.09], time: 412.39}
  - {start: [-4, 3.8], goal: [1.2, 2.7], time: 416.99}
  - {start: [0.13, 4.46], goal: [-5.22, 1.8], time: 422.3}
  - {start: [-2.76, 2.48], goal: [6.46, 4.45], time: 426.59}
  - {start: [5.3, 4.33], goal: [5.65, -2.15], time: 429.1}
  - {start: [-0.82, -4.47], goal: [-5.23, -2.23], time: 434.22}
  - {start: [-4.16, 2.11], goal: [4.85, 2.4], time: 438.09}
  - {start: [-0.56, 4.09], goal: [-3.06, -3.03], time: 443.14}
  - {start: [-4.11, 0.33], goal: [0.93, -4.3], time: 448.75}
  - {start: [2.98, -2.06], goal: [-4.6, -2.41], time: 452.65}
  - {start: [-3.94, -0.78], goal: [4.03, -2.83], time: 459.27}
  - {start: [-2.48, 2.79], goal: [3.45, 4.14], time: 465.3}
  - {start: [6, -0.7], goal: [4.75, 3.21], time: 468.51}
  - {start: [4.8, -0.87], goal: [5.92, 4.43], time: 473.06}
  - {start: [4.06, -4.21], goal: [2.71, 1.23], time: 475.98}
  - {start: [2.69, 2.44], goal: [-1.64, 1.06], time: 483.73}
  - {start: [-5.05, -4.39], goal: [-5.2, 0.01], time: 487.74}
  - {start: [2.46, 2.16], goal: [-2.01, 2.59], time: 490.69}
  - {start: [-6.32, -2.66], goal: [-6.19, 3.91], time: 495.34}
  - {start: [4.39, -1.66], goal: [2.83, 2.26], time: 502.14}
  - {start: [0.48, -3.65], goal: [-1.84, 1.72], time: 503.99}
  - {start: [-1.38, -3.1], goal: [-2.13, 3.47], time: 511.58}
  - {start: [2.31, 2.94], goal: [-2.28, 1.41], time: 517.01}
  - {start: [4.95, -2.85], goal: [-3.2, -1.57], time: 519.83}
  - {start: [0.92, -4.33], goal: [-4.9, -0.11], time: 526.84}
  - {start: [4.12, -3.16], goal: [-3.44, -0.74], time: 527.5}
  - {start: [-4.55, -4.28], goal: [-5.68, 4.43], time: 533.05}
  - {start: [3.56, 1.59], goal: [-0.2, -4.19], time: 541.19}
  - {start: [5.57, 1.25], goal: [6.1, -4.23], time: 544.06}
  - {start: [5.43, 1.41], goal: [5.44, -4.27], time: 546.76}
  - {start: [-0.87, -2.93], goal: [-1.8, 1.02], time: 552.46}
  - {start: [5.26, -0.8], goal: [-1.58, 4.46], time: 558.05}
  - {start: [3.95, -4.45], goal: [0.67, 2.65], time: 564.69}
  - {start: [5.37, 4.24], goal: [3.55, -3.65], time: 565.6}
  - {start: [3.15, 1.84], goal: [3.01, -4.14], time: 572.6}
delta: 0.05
predictor: {name: cv, model_set: all5}
planner: {algorithm: sst, deadline_ms: 50, cpu_time_budget: false, iterations: 0, refine: true, seed: 1, risk_model: chance, risk_temporal: shared-draw, horizon: 2.4, pedestrian_radius: 0.3, max_pedestrian_speed: 2, risk_weight: 10}
crowd: {source: synthetic, pattern: crossing, pedestrians: 16, seed: 7, duration: 600}
