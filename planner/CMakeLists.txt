# covnav::planner starts as an interface target over core; its sources arrive with its issue.
covnav_add_library(NAME planner)
target_link_libraries(covnav_planner INTERFACE covnav::collision)
