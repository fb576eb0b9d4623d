# rl: the trainer. Its torch-free parts (advantages, KL control) build without libtorch;
# the policies and PPO update on libtorch come with the trainer issue.
add_library(mtc_rl advantage.cpp)
target_link_libraries(mtc_rl PUBLIC mtc_options)
