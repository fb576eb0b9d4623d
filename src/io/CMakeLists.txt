# io: writers for results (CSV, figures, atomic files). No simulation logic.
add_library(mtc_io emission.cpp machine.cpp network_plot.cpp output_dir.cpp time_space.cpp)
target_link_libraries(mtc_io PUBLIC mtc_sim fmt::fmt)
