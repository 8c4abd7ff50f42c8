# A 14 m x 14 m plaza with a fountain in the middle; SFM-simulated pedestrians walk between random
# points on its edges, coming in from 3 m outside (entry: outside). The robot crosses the plaza.
# No dataset.
covnav_scenario: 1
name: plaza
map:
  bounds: {min: [-7, -7], max: [7, 7]}
  obstacles:
    - circle: {center: [0, 0], radius: 1.5}
    - box: {center: [-4.0, 4.0], half_extents: [0.6, 0.6], yaw: 0.4}
start: {position: [-6, -5], time: 10.0}
goal: {position: [6, 5], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: all5}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd: {source: synthetic, pattern: plaza, pedestrians: 20, seed: 11, duration: 120, entry: outside}
