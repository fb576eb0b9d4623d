# env: episode logic and metrics (observations, rewards, VecEnv come with the RL issue).
add_library(mtc_env baseline.cpp episode_metrics.cpp speed_stats.cpp)
target_link_libraries(mtc_env PUBLIC mtc_scenarios fmt::fmt)
