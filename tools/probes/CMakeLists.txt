# Hand-written RV controllers that measure how much control can gain in an environment
# (issue 13: understand a failure before changing knobs). Not part of the trainer.
add_executable(mtc_probe probe_main.cpp figure_eight_yield.cpp intersection_hold.cpp bottleneck_cap.cpp merge_slow.cpp figure_eight_reward.cpp ring_cruise.cpp)
target_link_libraries(mtc_probe PRIVATE mtc_env fmt::fmt)
set_target_properties(mtc_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
