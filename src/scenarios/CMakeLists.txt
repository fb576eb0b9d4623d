# scenarios: data builders for the five environments. Depends on sim only.
add_library(mtc_scenarios registry.cpp ring.cpp)
target_link_libraries(mtc_scenarios PUBLIC mtc_sim)
