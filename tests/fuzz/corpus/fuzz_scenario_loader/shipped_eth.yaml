# eth: the robot crosses the main pedestrian flow of the eth test scene at its busiest time
# (frame 10380, 27 pedestrians). The scene's own split models predict it (trained
# without this scene); real time step 0.6667 s per annotation.
covnav_scenario: 1
name: eth_crossing
map:
  bounds: {min: [-8.7, -4.2], max: [15.4, 14.2]}
start: {position: [6.61, 0.26], time: 690.00}
goal: {position: [6.61, 10.26], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: eth}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd:
  source: eth_ucy
  file: eth/test/biwi_eth.txt
  frames: [9780, 10980]
