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
  advantage_test.cpp)
target_link_libraries(mtc_tests PRIVATE mtc_env mtc_io mtc_render mtc_rl GTest::gtest GTest::gtest_main)
# The renderer's golden images (tests/data/<env>.pgm; MTC_UPDATE_GOLDEN=1 rewrites them).
target_compile_definitions(mtc_tests PRIVATE MTC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                           MTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(mtc_tests DISCOVERY_TIMEOUT 60)

# The command line as a user meets it: error lines, exit codes, files written.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:mtc>)
