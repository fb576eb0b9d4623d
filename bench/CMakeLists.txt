find_package(benchmark REQUIRED)
add_library(mtc_bench_cases sim_cases.cpp)
target_link_libraries(mtc_bench_cases PUBLIC mtc_scenarios benchmark::benchmark)
target_include_directories(mtc_bench_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(mtc_benchmarks benchmarks_main.cpp)
target_link_libraries(mtc_benchmarks PRIVATE mtc_bench_cases)
