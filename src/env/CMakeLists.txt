# env: episode logic and metrics (observations, rewards, VecEnv come with the RL issue).
add_library(mtc_env baseline.cpp config.cpp env_spec.cpp environment.cpp episode_scenario.cpp episode_metrics.cpp episode_view.cpp precise_obs.cpp reward.cpp slots.cpp speed_stats.cpp vec_env.cpp)
target_link_libraries(mtc_env PUBLIC mtc_scenarios mtc_render mtc_io fmt::fmt Threads::Threads)
# configs/ in the source tree, for runs started outside it.
target_compile_definitions(mtc_env PRIVATE MTC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
