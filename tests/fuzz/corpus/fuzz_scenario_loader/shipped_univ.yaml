# univ: the robot crosses the main pedestrian flow of the univ test scene at its busiest time
# (frame 2520, 52 pedestrians). The scene's own split models predict it (trained
# without this scene); real time step 0.4000 s per annotation.
covnav_scenario: 1
name: univ_crossing
map:
  bounds: {min: [-1.2, -1.2], max: [16.4, 14.9]}
start: {position: [8.36, 2.46], time: 98.80}
goal: {position: [8.36, 12.46], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: univ}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd:
  source: eth_ucy
  file: univ/test/students003.txt
  frames: [1520, 3520]
