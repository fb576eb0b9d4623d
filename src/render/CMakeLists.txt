# render: bird's-eye-view images (the policies' pixels). Depends on sim only.
add_library(mtc_render raster.cpp lane_table.cpp road_layer.cpp bev.cpp)
target_link_libraries(mtc_render PUBLIC mtc_sim)
