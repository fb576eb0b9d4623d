# The mtc command line: one file per subcommand, no logic worth testing.
add_executable(mtc main.cpp cmd_simulate.cpp cmd_bench.cpp cmd_envs.cpp scenario_flags.cpp cmd_baseline.cpp cmd_render.cpp
                   cmd_train.cpp cmd_validate.cpp engine_flag.cpp cmd_eval.cpp cmd_sweep.cpp cmd_reproduce.cpp seed_flag.cpp checkpoint_flag.cpp
                   dist_flags.cpp test_hooks.cpp)
target_link_libraries(mtc PRIVATE mtc_env mtc_io mtc_rl mtc_eval mtc_bench_cases mtc_bench_train CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
if(MTC_HAVE_SUMO)
  target_link_libraries(mtc PRIVATE mtc_sumo)
  target_compile_definitions(mtc PRIVATE MTC_HAVE_SUMO=1)
endif()
set_target_properties(mtc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
