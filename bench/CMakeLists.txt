find_package(benchmark REQUIRED)
add_library(mtc_bench_cases env_cases.cpp render_cases.cpp sim_cases.cpp)
target_link_libraries(mtc_bench_cases PUBLIC mtc_env mtc_render benchmark::benchmark)
target_include_directories(mtc_bench_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The trainer's cases need libtorch; they are a separate library so the others stay light.
add_library(mtc_bench_train train_cases.cpp)
target_link_libraries(mtc_bench_train PUBLIC mtc_rl benchmark::benchmark)
target_include_directories(mtc_bench_train PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(mtc_benchmarks benchmarks_main.cpp)
target_link_libraries(mtc_benchmarks PRIVATE mtc_bench_cases)
