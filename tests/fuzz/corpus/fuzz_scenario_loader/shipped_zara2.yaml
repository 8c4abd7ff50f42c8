# zara2: the robot crosses the main pedestrian flow of the zara2 test scene at its busiest time
# (frame 7780, 20 pedestrians). The scene's own split models predict it (trained
# without this scene); real time step 0.4000 s per annotation.
covnav_scenario: 1
name: zara2_crossing
map:
  bounds: {min: [-1.4, -1.3], max: [16.6, 14.9]}
start: {position: [7.63, 0.66], time: 309.20}
goal: {position: [7.63, 10.66], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: zara2}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd:
  source: eth_ucy
  file: zara2/test/crowds_zara02.txt
  frames: [6780, 8780]
