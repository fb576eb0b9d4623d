# sim: road network, vehicles, car following, safe speed. Standard library only.
add_library(mtc_sim demand.cpp insertion.cpp junction.cpp lane_index.cpp motion.cpp network.cpp rng.cpp state.cpp step.cpp zipper.cpp)
target_link_libraries(mtc_sim PUBLIC mtc_options)
