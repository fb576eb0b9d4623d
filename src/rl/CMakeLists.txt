# rl: the trainer. Torch-free parts (advantages, KL control, the config) are one library;
# the networks, PPO, rollouts, checkpoints and the training loop build on libtorch.
add_library(mtc_rl_core advantage.cpp checkpoint_file.cpp progress_log.cpp run_flags.cpp train_config.cpp)
target_link_libraries(mtc_rl_core PUBLIC mtc_options mtc_env mtc_io fmt::fmt nlohmann_json::nlohmann_json)

add_library(mtc_rl allocator.cpp networks.cpp shard_adam.cpp ppo.cpp rollout.cpp teacher.cpp rule_teacher.cpp checkpoint.cpp run_folder.cpp train_log.cpp
                   process_group.cpp work_queue.cpp shard_reduce.cpp batch_gather.cpp evaluation.cpp trainer.cpp)
# Distributed training (process_group.cpp) uses libtorch's c10d with Gloo; Debian builds
# c10d's Gloo backend into libtorch but ships Gloo's headers and library in libgloo-dev.
find_library(MTC_GLOO_LIBRARY gloo REQUIRED)
find_path(MTC_GLOO_INCLUDE_DIR gloo/context.h REQUIRED)  # (a standard include folder)
target_link_libraries(mtc_rl PUBLIC mtc_rl_core mtc_env mtc_io torch fmt::fmt nlohmann_json::nlohmann_json
                      ${MTC_GLOO_LIBRARY})

# libtorch's headers dominate compile time: parse them once.
target_precompile_headers(mtc_rl PRIVATE <torch/torch.h>)
# The fused optimizer step's square root vectorizes only without errno (which the
# precompiled header was not built with).
set_source_files_properties(shard_adam.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno"
                                                      SKIP_PRECOMPILE_HEADERS ON)
# (c10d declares ProcessGroupGloo only with USE_C10D_GLOO, which Torch's CMake config
# defines for every target that links torch.)
