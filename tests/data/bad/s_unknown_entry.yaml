covnav_scenario: 1
name: bad
map:
  bounds: {min: [-7, -7], max: [7, 7]}
  obstacles:
    - circle: {center: [0, 0], radius: 1.5}
start: {position: [-6, -5], time: 10.0}
goal: {position: [6, 5], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: all5}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd: {source: synthetic, pattern: plaza, pedestrians: 10, seed: 11, duration: 60, entry: door}
