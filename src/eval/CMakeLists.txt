# eval: the paper's evaluation protocol, sweeps, figures and the reproduce pipeline.
# Only evaluator.cpp includes libtorch; every header here is torch-free.
add_library(mtc_eval_core baseline_tables.cpp protocol.cpp recording_engine.cpp figures.cpp seeds.cpp
                          validation_tables.cpp)
target_link_libraries(mtc_eval_core PUBLIC mtc_options mtc_env mtc_io fmt::fmt
                                            nlohmann_json::nlohmann_json)

add_library(mtc_eval evaluator.cpp results.cpp recipes.cpp reproduce.cpp report.cpp run_outcome.cpp
                     sweep_figures.cpp)
target_link_libraries(mtc_eval PUBLIC mtc_eval_core mtc_rl nlohmann_json::nlohmann_json)
