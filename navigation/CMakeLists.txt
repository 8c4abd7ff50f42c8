# covnav::navigation: the loop a robot runs (docs/embedding.md): tracks in, the predictor, the
# risk-aware planner or a controller people run instead (src/controllers/, docs/controllers.md),
# a command out, with its clock and its promise accounting (the risk budget per drive); and the
# continuous-time closest approach of two moving points. Below the experiment layer (covnav::scenarios uses it); depends on the
# planner and on the predictor interface of covnav::prediction_data only: no libtorch, no
# experiment code.
covnav_add_library(NAME navigation SOURCES
  src/closest_approach.cpp
  src/controllers/controller.cpp
  src/controllers/dwa.cpp
  src/controllers/mpc.cpp
  src/controllers/orca.cpp
  src/controllers/orca_lp.cpp
  src/controllers/social_force.cpp
  src/navigation_loop.cpp
  src/risk_budget.cpp)
target_link_libraries(covnav_navigation PUBLIC covnav::planner covnav::prediction_data)
