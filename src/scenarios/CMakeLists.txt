# scenarios: data builders for the five environments. Depends on sim only.
add_library(mtc_scenarios bottleneck.cpp bottleneck_bound.cpp build.cpp common.cpp figure_eight.cpp intersection.cpp merge.cpp registry.cpp ring.cpp)
target_link_libraries(mtc_scenarios PUBLIC mtc_sim)
