# Two perpendicular pedestrian streams (SFM-simulated, seeded) meeting in the middle of a 16 m x
# 12 m hall with a pillar: one along the hall, in through its open ends, one across it, in
# through doorways in its long walls (|x| < 3.8 m); walkers come in from 3 m outside (entry:
# outside). The robot crosses diagonally through the intersection. No dataset.
covnav_scenario: 1
name: crossing_streams
map:
  bounds: {min: [-8, -6], max: [8, 6]}
  obstacles:
    - segment: {a: [-8, -6], b: [-3.8, -6], thickness: 0.2}
    - segment: {a: [3.8, -6], b: [8, -6], thickness: 0.2}
    - segment: {a: [-8, 6], b: [-3.8, 6], thickness: 0.2}
    - segment: {a: [3.8, 6], b: [8, 6], thickness: 0.2}
    - circle: {center: [3.5, 3.0], radius: 0.5}
start: {position: [-6.5, -4.5], time: 10.0}
goal: {position: [6.5, 4.5], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: all5}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd: {source: synthetic, pattern: crossing, pedestrians: 16, seed: 7, duration: 120, entry: outside}
