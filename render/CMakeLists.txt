find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
find_package(assimp CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

add_library(hb_render
  camera.cpp
  child_process.cpp
  font.cpp
  frame_queue.cpp
  gl_context.cpp
  gl_draw.cpp
  gpu_mesh.cpp
  mesh.cpp
  mesh_paths.cpp
  output_dir.cpp
  png_sequence_sink.cpp
  png_writer.cpp
  polygon.cpp
  progress_bar.cpp
  renderer.cpp
  scene_painter.cpp
  text_layout.cpp
  text_painter.cpp
  video_sink.cpp)
hb_room(hb_render render)
target_link_libraries(hb_render
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE PkgConfig::OSMESA PkgConfig::FREETYPE PkgConfig::LIBPNG ZLIB::ZLIB assimp::assimp
          hb_warnings)
