#include "render/camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Geometry>

namespace hb::render {
namespace {

// a steep view like the thesis screenshots (Figures 3.2, 3.15)
constexpr double kElevation_rad = 0.98;
constexpr double kFovY_rad = 0.70;
// share of the frame the untilted board may fill; the rest is for tilt and text
constexpr double kFillWidth = 0.86;
constexpr double kFillHeight = 0.78;

Eigen::Vector2d project_world(const Camera& camera, const Eigen::Vector3d& p) {
  const Eigen::Vector4d clip = projection_matrix(camera) * view_matrix(camera) * p.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1.0) * 0.5 * camera.width_px, (1.0 - ndc.y()) * 0.5 * camera.height_px};
}

std::array<Eigen::Vector3d, 8> board_corners(const Board& board) {
  const double hx = board.width_u / 2 + board.rim_width_u;
  const double hz = board.depth_u / 2 + board.rim_width_u;
  std::array<Eigen::Vector3d, 8> c;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double y = (i & 4) ? board.rim_height_u : -board.thickness_u;
    c[i] = {(i & 1) ? hx : -hx, y, (i & 2) ? hz : -hz};
  }
  return c;
}

bool board_fits(const Board& board, const Camera& camera) {
  for (const Eigen::Vector3d& c : board_corners(board)) {
    const Eigen::Vector2d p = project_world(camera, c);
    const double dx = std::abs(p.x() / camera.width_px - 0.5);
    const double dy = std::abs(p.y() / camera.height_px - 0.5);
    if (dx > kFillWidth / 2 || dy > kFillHeight / 2) return false;
  }
  return true;
}

Camera camera_at(double distance_u, int width_px, int height_px) {
  Camera camera;
  camera.width_px = width_px;
  camera.height_px = height_px;
  camera.fov_y_rad = kFovY_rad;
  camera.eye_u = {0.0, distance_u * std::sin(kElevation_rad),
                  distance_u * std::cos(kElevation_rad)};
  camera.near_u = distance_u * 0.2;
  camera.far_u = distance_u * 3.0;
  return camera;
}

}  // namespace

Camera board_camera(const Board& board, int width_px, int height_px) {
  // bisection on the distance: the nearest camera that still sees every corner
  double lo_u = 1.0;
  double hi_u = 100.0 * std::max({board.width_u, board.depth_u, 1.0});
  for (int i = 0; i < 60; ++i) {
    const double mid_u = 0.5 * (lo_u + hi_u);
    (board_fits(board, camera_at(mid_u, width_px, height_px)) ? hi_u : lo_u) = mid_u;
  }
  return camera_at(hi_u, width_px, height_px);
}

Eigen::Matrix4d board_to_world(const Board& board) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(board.tilt_z_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(board.tilt_x_rad, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = r;
  return m;
}

Eigen::Matrix4d view_matrix(const Camera& camera) {
  const Eigen::Vector3d f = (camera.target_u - camera.eye_u).normalized();
  const Eigen::Vector3d s = f.cross(camera.up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(camera.eye_u);
  m(1, 3) = -u.dot(camera.eye_u);
  m(2, 3) = f.dot(camera.eye_u);
  return m;
}

Eigen::Matrix4d projection_matrix(const Camera& camera) {
  const double aspect = static_cast<double>(camera.width_px) / camera.height_px;
  const double f = 1.0 / std::tan(camera.fov_y_rad / 2);
  const double n = camera.near_u;
  const double fa = camera.far_u;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (fa + n) / (n - fa);
  m(2, 3) = 2 * fa * n / (n - fa);
  m(3, 2) = -1.0;
  return m;
}

Eigen::Vector2d project_to_pixel(const Scene& scene, const Camera& camera,
                                 const Eigen::Vector3d& board_point_u) {
  const Eigen::Vector4d world = board_to_world(scene.board) * board_point_u.homogeneous();
  return project_world(camera, world.head<3>());
}

}  // namespace hb::render
