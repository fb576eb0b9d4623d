# render: bird's-eye-view images (the policies' pixels). Depends on sim only.
add_library(mtc_render raster.cpp lane_table.cpp road_layer.cpp bev.cpp)
target_link_libraries(mtc_render PUBLIC mtc_sim)
# The crop/mask and coverage loops are byte and float loops that pay off vectorised; GCC 12
# vectorises only at -O3. (No fast-math: results stay bit-identical.)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(mtc_render PRIVATE -O3)
endif()
