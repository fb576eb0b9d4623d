# io: writers for results (CSV, figures, atomic files). No simulation logic.
add_library(mtc_io atomic_file.cpp config.cpp csv_merge.cpp process_launch.cpp run_lock.cpp time_space_buffer.cpp emission.cpp gif.cpp image.cpp machine.cpp network_plot.cpp output_dir.cpp tfrecord.cpp time_space.cpp)
target_link_libraries(mtc_io PUBLIC mtc_sim fmt::fmt yaml-cpp PkgConfig::STB PkgConfig::CGIF)

# The revision of the sources this binary was built from (io::git_revision), refreshed at
# every build: results record the code that made them, wherever the binary runs.
set(MTC_REVISION_HEADER ${CMAKE_BINARY_DIR}/generated/build_revision.h)
add_custom_target(mtc_build_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${MTC_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_revision.cmake
  BYPRODUCTS ${MTC_REVISION_HEADER}
  COMMENT "source revision")
add_dependencies(mtc_io mtc_build_revision)
target_include_directories(mtc_io PRIVATE ${CMAKE_BINARY_DIR}/generated)
