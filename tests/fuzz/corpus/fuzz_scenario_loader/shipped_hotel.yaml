# hotel: the robot crosses the main pedestrian flow of the hotel test scene at its busiest time
# (frame 16170, 18 pedestrians). The scene's own split models predict it (trained
# without this scene); real time step 0.4000 s per annotation.
covnav_scenario: 1
name: hotel_crossing
map:
  bounds: {min: [-4.2, -11.3], max: [5.3, 5.3]}
start: {position: [-1.65, -2.05], time: 644.80}
goal: {position: [4.35, -2.05], tolerance: 0.3}
delta: 0.05
predictor: {name: cv, model_set: hotel}
planner: {algorithm: sst, deadline_ms: 50, refine: true, seed: 1}
crowd:
  source: eth_ucy
  file: hotel/test/biwi_hotel.txt
  frames: [15170, 17170]
