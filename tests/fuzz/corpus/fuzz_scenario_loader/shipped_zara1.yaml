# zara1: the robot crosses the main pedestrian flow of the zara1 test scene at its busiest time
# (frame 5430, 20 pedestrians). The scene's own split models predict it (trained
# without this scene); real time step 0.4000 s per annotation.
covnav_scenario: 1
name: zara1_crossing
map:
  bounds: {min: [-1.1, -1.4], max: [16.5, 13.4]}
start: {position: [8.69, -0.38], time: 215.20}
goal: {position: [8.69, 9.62], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: zara1}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd:
  source: eth_ucy
  file: zara1/test/crowds_zara01.txt
  frames: [4430, 6430]
