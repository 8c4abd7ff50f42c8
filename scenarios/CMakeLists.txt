# covnav::scenarios starts as an interface target over core; its sources arrive with its issue.
covnav_add_library(NAME scenarios)
target_link_libraries(covnav_scenarios INTERFACE covnav::planner)
