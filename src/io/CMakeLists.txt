# io: writers for results (CSV, figures, atomic files). No simulation logic.
add_library(mtc_io emission.cpp output_dir.cpp time_space.cpp machine.cpp)
target_link_libraries(mtc_io PUBLIC mtc_sim fmt::fmt)
