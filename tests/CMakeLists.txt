find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(mtc_tests
  rng_test.cpp
  network_test.cpp
  driver_test.cpp
  ring_test.cpp
  determinism_test.cpp
  speed_stats_test.cpp
  registry_test.cpp
  scenarios_test.cpp
  fidelity_test.cpp
  raster_test.cpp
  render_test.cpp
  config_test.cpp
  env_test.cpp
  tfrecord_test.cpp
  advantage_test.cpp
  reliability_test.cpp
  tables_test.cpp)
target_link_libraries(mtc_tests PRIVATE mtc_env mtc_io mtc_render mtc_rl_core mtc_eval_core GTest::gtest
                                        GTest::gtest_main)
# The renderer's golden images (tests/data/<env>.pgm; MTC_UPDATE_GOLDEN=1 rewrites them).
target_compile_definitions(mtc_tests PRIVATE MTC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                           MTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Label `unit`: the torch-free tests that CI also runs under ASan + UBSan (ctest --preset
# sanitize, scripts/test.sh).
gtest_discover_tests(mtc_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The step's contract on every environment, against the simulator and scenarios alone:
# results independent of the slots vehicles occupy (order_test), and no allocation
# (alloc_test, its own binary since it replaces global operator new).
add_executable(mtc_order_tests order_test.cpp)
target_link_libraries(mtc_order_tests PRIVATE mtc_scenarios GTest::gtest GTest::gtest_main)
gtest_discover_tests(mtc_order_tests DISCOVERY_TIMEOUT 60)
add_executable(mtc_alloc_tests alloc_test.cpp)
target_link_libraries(mtc_alloc_tests PRIVATE mtc_scenarios GTest::gtest GTest::gtest_main)
gtest_discover_tests(mtc_alloc_tests DISCOVERY_TIMEOUT 60)

# The trainer's libtorch parts: a separate binary so the other tests build without torch.
add_executable(mtc_rl_tests rl_test.cpp)
target_link_libraries(mtc_rl_tests PRIVATE mtc_rl GTest::gtest GTest::gtest_main)
target_precompile_headers(mtc_rl_tests PRIVATE <torch/torch.h>)
gtest_discover_tests(mtc_rl_tests DISCOVERY_TIMEOUT 60)

# No code outside the registry compares an environment's name (issue 16 goal 2).
add_test(NAME env_name_lint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/env_name_lint.sh ${PROJECT_SOURCE_DIR})
# The command line as a user meets it: error lines, exit codes, files written.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mtc>)
# Run folders under kills at every rename and write, a second writer, refused resumes,
# damaged checkpoints and a full disk (strace's fault injection; docs/reliability.md).
add_test(NAME run_folder COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_folder_test.sh $<TARGET_FILE:mtc>)
# Distributed training over loopback: 2 ranks = 1 rank x 2 threads, kills, hangs, bad
# rendezvous (docs/distributed.md).
add_test(NAME distributed COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/distributed_test.sh $<TARGET_FILE:mtc>)
# Runs and sweep settings spread over ranks: reproduce and sweep --nproc 2 = one process,
# a killed rank, a dead rank of a launcher's job.
add_test(NAME distributed_jobs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/distributed_jobs_test.sh $<TARGET_FILE:mtc>)
# Two hosts simulated by two network namespaces and a veth pair (skipped without root).
add_test(NAME distributed_netns COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/distributed_netns_test.sh $<TARGET_FILE:mtc>)
set_tests_properties(distributed_netns PROPERTIES SKIP_RETURN_CODE 77)

# The SUMO backend, run for real (only when it was built). Each test starts its own
# process (gtest_discover_tests), as libsumo allows one simulation per process.
if(MTC_HAVE_SUMO)
  add_executable(mtc_sumo_tests sumo_test.cpp)
  target_link_libraries(mtc_sumo_tests PRIVATE mtc_sumo GTest::gtest GTest::gtest_main)
  gtest_discover_tests(mtc_sumo_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS sumo)
endif()

# Evaluation (links libtorch through mtc_eval): protocol, determinism, train -> eval smoke.
add_executable(mtc_eval_tests eval_test.cpp rule_teacher_test.cpp)
target_link_libraries(mtc_eval_tests PRIVATE mtc_eval GTest::gtest GTest::gtest_main)
target_compile_definitions(mtc_eval_tests PRIVATE MTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(mtc_eval_tests DISCOVERY_TIMEOUT 60)

# Golden hashes of every environment's simulated state and observations at 1, 2 and 4
# threads (tests/data/golden_hashes.tsv; MTC_UPDATE_GOLDEN=1 rewrites it).
add_executable(mtc_golden_tests golden_test.cpp)
target_link_libraries(mtc_golden_tests PRIVATE mtc_env GTest::gtest GTest::gtest_main)
target_compile_definitions(mtc_golden_tests PRIVATE MTC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(mtc_golden_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden)

# libFuzzer targets for configs (+ --set) and checkpoint files (tests/fuzz/), built by clang in
# their own CMake build (libFuzzer needs clang; the rest of mtc is g++), then run by ctest for
# a bounded time each (MTC_FUZZ_SECONDS, docs/reliability.md). Skipped, with a message, where
# Debian's clang-14 and libclang-rt-14-dev are not installed (scripts/install-deps.sh has them).
option(MTC_FUZZ "Build and run the libFuzzer targets (needs clang++-14)" ON)
set(MTC_FUZZ_SECONDS 20 CACHE STRING "seconds ctest fuzzes each target")
find_program(MTC_FUZZ_CXX NAMES clang++-14 clang++)
find_file(MTC_LIBFUZZER libclang_rt.fuzzer-x86_64.a PATHS /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux
          /usr/lib/llvm-14/lib/clang/14/lib/linux NO_DEFAULT_PATH)
if(MTC_FUZZ AND MTC_FUZZ_CXX AND MTC_LIBFUZZER)
  include(ExternalProject)
  set(MTC_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz)
  ExternalProject_Add(mtc_fuzz
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${MTC_FUZZ_DIR}
    CMAKE_GENERATOR Ninja
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${MTC_FUZZ_CXX}
    # Two jobs: the inner ninja does not share the outer one's -j (the machines have 2 cores).
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${MTC_FUZZ_DIR} -j 2
    BUILD_ALWAYS ON  # the inner build decides what is stale (it reads src/ directly)
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${MTC_FUZZ_DIR}/config_fuzz ${MTC_FUZZ_DIR}/checkpoint_fuzz)
  set(MTC_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  add_test(NAME fuzz_config
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${MTC_FUZZ_DIR}/config_fuzz
                   ${MTC_FUZZ_SECONDS} ${MTC_FUZZ_CORPUS}/config ${PROJECT_SOURCE_DIR}/configs)
  add_test(NAME fuzz_checkpoint
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh
                   ${MTC_FUZZ_DIR}/checkpoint_fuzz ${MTC_FUZZ_SECONDS} ${MTC_FUZZ_CORPUS}/checkpoint)
  # No TIMEOUT: run_fuzzer.sh stops itself (-max_total_time), however long MTC_FUZZ_SECONDS is.
  set_tests_properties(fuzz_config fuzz_checkpoint PROPERTIES LABELS fuzz)
else()
  message(STATUS "fuzz targets skipped: MTC_FUZZ is OFF or clang++-14 / libclang-rt-14-dev "
                 "missing (bash scripts/install-deps.sh)")
endif()
# No function over 80 lines outside tests but those still listed (issue 16 goal 6).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME function_length
         COMMAND ${Python3_EXECUTABLE} tools/lint/function_length.py --max 80
                 --allow tools/lint/long_functions_allowed.txt src apps tools bench
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
