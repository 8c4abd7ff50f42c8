# covnav::collision starts as an interface target over core; its sources arrive with its issue.
covnav_add_library(NAME collision)
target_link_libraries(covnav_collision INTERFACE covnav::core)
