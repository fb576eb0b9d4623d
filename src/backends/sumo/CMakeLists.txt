# backends/sumo: the same State advanced by SUMO through libsumo (optional: skipped when
# SUMO is not installed; see the top-level CMakeLists.txt).
add_library(mtc_sumo demand_export.cpp lane_map.cpp network_export.cpp reference_setup.cpp
                     run_dir.cpp sumo_engine.cpp xml_writer.cpp)
target_link_libraries(mtc_sumo PUBLIC mtc_env mtc_options PRIVATE ${MTC_SUMOCPP_LIBRARY})
target_include_directories(mtc_sumo SYSTEM PRIVATE ${MTC_SUMO_INCLUDE_DIR})
target_compile_definitions(mtc_sumo PRIVATE MTC_NETCONVERT="${MTC_NETCONVERT}"
                                            MTC_SUMO_HOME="${MTC_SUMO_HOME}")
