# io: writers for results (CSV, figures, atomic files). No simulation logic.
add_library(mtc_io config.cpp emission.cpp gif.cpp image.cpp machine.cpp network_plot.cpp output_dir.cpp tfrecord.cpp time_space.cpp)
target_link_libraries(mtc_io PUBLIC mtc_sim fmt::fmt yaml-cpp PkgConfig::STB PkgConfig::CGIF)
