add_library(hb_physics board.cpp tilt.cpp)
hb_room(hb_physics physics)
target_link_libraries(hb_physics PUBLIC box2d::box2d Eigen3::Eigen PRIVATE hb_warnings)
