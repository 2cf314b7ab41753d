#include "viewplan/core/stereo_camera.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace viewplan::core {

namespace {

double Radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

[[noreturn]] void Reject(const StereoCameraConfig& config, const std::string& why) {
  throw std::invalid_argument("camera '" + config.name + "': " + why);
}

/// Optical frame in the body frame: optical z = body x (forward), x = -body y (right),
/// y = -body z (down).
Matrix3d OpticalInBody() {
  Matrix3d rotation;
  rotation << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return rotation;
}

}  // namespace

namespace {

/// The paper's cameras differ in name, aperture and focal length; the pitch (6 µm) is an
/// assumption shared by both.
StereoCameraConfig PaperCamera(const char* name, double aperture_deg, double focal_length) {
  StereoCameraConfig config;
  config.name = name;
  config.aperture_deg = aperture_deg;
  config.focal_length = focal_length;
  config.pixel_pitch = 6e-6;
  return config;
}

}  // namespace

StereoCameraConfig PaperWideCamera() { return PaperCamera("wide", 60.0, 0.002); }
StereoCameraConfig PaperTeleCamera() { return PaperCamera("tele", 30.0, 0.020); }

const char* CameraModelName(CameraModel model) {
  return model == CameraModel::kImage ? "image" : "geometric";
}

int PixelColumns(const StereoIntrinsics& camera) {
  return static_cast<int>(std::ceil(camera.image_size));
}

StereoIntrinsics MakeIntrinsics(const StereoCameraConfig& config) {
  if (!(config.aperture_deg > 0.0 && config.aperture_deg < 180.0)) {
    Reject(config, "aperture_deg must be in (0, 180), not " + std::to_string(config.aperture_deg));
  }
  if (!(config.baseline > 0.0) || !std::isfinite(config.baseline)) {
    Reject(config, "baseline must be positive, not " + std::to_string(config.baseline));
  }
  if (!(config.pixel_sigma > 0.0) || !std::isfinite(config.pixel_sigma)) {
    Reject(config, "pixel_sigma must be positive, not " + std::to_string(config.pixel_sigma));
  }
  if (!(config.min_depth >= 0.0) || !std::isfinite(config.min_depth)) {
    Reject(config, "min_depth must be >= 0, not " + std::to_string(config.min_depth));
  }
  if (config.max_range &&
      !(*config.max_range > config.min_depth && std::isfinite(*config.max_range))) {
    Reject(config, "max_range must be finite and beyond min_depth, not " +
                       std::to_string(*config.max_range));
  }
  const double tan_half = std::tan(Radians(config.aperture_deg) / 2.0);
  const bool has_lens = config.focal_length.has_value() || config.pixel_pitch.has_value();
  if (has_lens && !(config.focal_length && config.pixel_pitch)) {
    Reject(config, "focal_length and pixel_pitch go together");
  }
  if (!has_lens && !config.resolution_px) {
    Reject(config, "give focal_length and pixel_pitch, or resolution_px");
  }

  StereoIntrinsics intrinsics;
  intrinsics.baseline = config.baseline;
  intrinsics.pixel_sigma = config.pixel_sigma;
  intrinsics.min_depth = config.min_depth;
  if (config.max_range) intrinsics.max_range = *config.max_range;
  intrinsics.mount_offset = config.mount_offset;
  if (config.model == CameraModel::kImage && config.image.plan_whole_tags) {
    intrinsics.feature_extent = config.image.marker_size / std::numbers::sqrt2;
  }
  if (has_lens) {
    if (!(*config.focal_length > 0.0) || !(*config.pixel_pitch > 0.0)) {
      Reject(config, "focal_length and pixel_pitch must be positive");
    }
    intrinsics.focal_px = *config.focal_length / *config.pixel_pitch;
    intrinsics.image_size = 2.0 * intrinsics.focal_px * tan_half;
  }
  if (config.resolution_px) {
    if (!(*config.resolution_px >= 1.0)) Reject(config, "resolution_px must be at least 1");
    const double focal_px = *config.resolution_px / 2.0 / tan_half;
    if (has_lens && std::abs(focal_px - intrinsics.focal_px) > 0.01 * intrinsics.focal_px) {
      std::ostringstream why;
      why << "inconsistent: focal_length / pixel_pitch gives " << intrinsics.focal_px
          << " px, but resolution_px " << *config.resolution_px << " and aperture "
          << config.aperture_deg << " deg give " << focal_px << " px";
      Reject(config, why.str());
    }
    intrinsics.focal_px = focal_px;
    intrinsics.image_size = *config.resolution_px;
  }
  return intrinsics;
}

CameraPose CameraPoseInWorld(const Vector3d& p_WH, double heading, double pan, double tilt,
                             const Vector3d& mount_offset) {
  // Tilt up is a negative rotation about the body's y axis (left).
  return {p_WH + RotationZ(heading) * mount_offset,
          RotationZ(heading + pan) * RotationY(-tilt) * OpticalInBody()};
}

Vector3d ToCamera(const CameraPose& X_WC, const Vector3d& p_W) {
  return X_WC.R_WC.transpose() * (p_W - X_WC.p_WC);
}

Eigen::Vector4d ProjectStereo(const StereoIntrinsics& camera, const Vector3d& p_C) {
  const double f = camera.focal_px;
  const double centre = camera.image_size / 2.0;
  const double half_baseline = camera.baseline / 2.0;
  const double z = p_C.z();
  return {centre + f * (p_C.x() + half_baseline) / z, centre + f * p_C.y() / z,
          centre + f * (p_C.x() - half_baseline) / z, centre + f * p_C.y() / z};
}

Eigen::Matrix<double, 4, 3> ProjectStereoJacobian(const StereoIntrinsics& camera,
                                                  const Vector3d& p_C) {
  const double f = camera.focal_px;
  const double half_baseline = camera.baseline / 2.0;
  const double z = p_C.z();
  Eigen::Matrix<double, 4, 3> jacobian;
  jacobian << f / z, 0, -f * (p_C.x() + half_baseline) / (z * z),  //
      0, f / z, -f * p_C.y() / (z * z),                            //
      f / z, 0, -f * (p_C.x() - half_baseline) / (z * z),          //
      0, f / z, -f * p_C.y() / (z * z);
  return jacobian;
}

bool InFieldOfView(const StereoIntrinsics& camera, const Vector3d& p_C, double margin_px) {
  if (!(p_C.z() > camera.min_depth) || p_C.z() <= 0.0) return false;
  if (p_C.squaredNorm() > camera.max_range * camera.max_range) return false;
  const Eigen::Vector4d pixels = ProjectStereo(camera, p_C);
  return (pixels.array() >= margin_px).all() &&
         (pixels.array() <= camera.image_size - margin_px).all();
}

Matrix3d TriangulationCovarianceWorld(const StereoIntrinsics& camera, const Vector3d& offset_W) {
  const double range = offset_W.norm();
  const Vector3d ray = offset_W / range;
  const double f = camera.focal_px;
  const double sigma_range =
      range * range * std::numbers::sqrt2 * camera.pixel_sigma / (f * camera.baseline);
  const double sigma_across = range * camera.pixel_sigma / (std::numbers::sqrt2 * f);
  const Matrix3d along = ray * ray.transpose();
  return sigma_range * sigma_range * along +
         sigma_across * sigma_across * (Matrix3d::Identity() - along);
}

}  // namespace viewplan::core
