// A pinhole stereo pair on a pan/tilt head (paper §4.1: ideal cameras, no distortion or
// quantization), its field of view, and the measurement it gives the filter.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>

#include "viewplan/core/geometry.hpp"

namespace viewplan::core {

/// How a camera measures. kGeometric: the paper's ideal camera, the true point plus the
/// noise of TriangulationCovarianceWorld (core::Observe). kImage: it renders its images and
/// finds the features in them (the imaging library; issue 17), beyond the paper.
enum class CameraModel { kGeometric, kImage };
const char* CameraModelName(CameraModel model);

/// The image model's scene and sensor (scenario `cameras.<name>.image`); assumptions, none
/// of them the paper's (docs/model.md).
struct ImageModelConfig {
  double marker_size = 0.5;         ///< edge of each feature's AprilTag [m]
  double blur_sigma = 0.6;          ///< Gaussian point spread [px]; 0 for none
  double noise_sigma = 2.0;         ///< additive noise [grey levels of 255]; 0 for none
  double background = 110.0;        ///< grey level of what is not a marker
  double max_row_difference = 2.0;  ///< a left/right pair further apart in rows is refused [px]
  /// The detector looks for tag outlines in an image this many times smaller (libapriltag's
  /// quad_decimate; the corners are then refined at full resolution): 2 is about 4x faster
  /// and loses the smallest tags (docs/model.md).
  double decimate = 1.0;
  /// The detector searches for outlines only where the grey levels around a 4x4 tile span
  /// at least this much (libapriltag's min_white_black_diff). Its default, 5, is under the
  /// span of the rendered noise alone (about 5 sigma over a tile's 144 neighbours), so every
  /// tile of plain background was searched: 40 is 10x faster and loses no tag (docs/model.md).
  double min_contrast = 40.0;
  /// The planners count a feature as visible only when its whole tag fits in the image,
  /// not just its centre: the tag's half-diagonal at the feature's estimated range is added
  /// to the planner's visibility margin (StereoIntrinsics::feature_extent). False plans for
  /// points, as the geometric model, and loses the tags the border cuts (docs/results.md).
  bool plan_whole_tags = true;

  bool operator==(const ImageModelConfig&) const = default;
};

/// How far one camera turns, where it is not as far as the planner grid's directions
/// (scenario `cameras.<name>`: issue 20); each bound not given is the grid's [deg].
struct PanTiltLimits {
  std::optional<double> pan_min_deg, pan_max_deg;
  std::optional<double> tilt_min_deg, tilt_max_deg;
  std::optional<double> max_slew_deg;

  bool operator==(const PanTiltLimits&) const = default;
};

/// A stereo camera as configured. Give the focal length and pixel pitch (the image size
/// then follows from the aperture), or the resolution (the focal length in pixels then
/// follows from the aperture), or all three: then they must agree (MakeIntrinsics).
struct StereoCameraConfig {
  std::string name = "wide";
  double aperture_deg = 60.0;           ///< full field of view, both axes
  std::optional<double> focal_length;   ///< [m]
  std::optional<double> pixel_pitch;    ///< [m]
  std::optional<double> resolution_px;  ///< image width = height [px]
  double baseline = 0.20;               ///< [m] (assumption)
  double pixel_sigma = 0.5;             ///< per pixel coordinate [px] (assumption)
  double min_depth = 0.3;               ///< nothing closer is measured [m] (assumption)
  /// Nothing farther from the stereo centre is measured [m]: the range over which the
  /// pair still matches (scenario `cameras.<name>.max_range`; docs/model.md has a rule for
  /// choosing it from the optics). None, as in the paper: every distance.
  std::optional<double> max_range;
  CameraModel model = CameraModel::kGeometric;
  /// Lens distortion [k1, k2, p1, p2, k3] (OpenCV's order, ROS's plumb_bob); the image
  /// model only: the geometric one is the paper's ideal lens.
  std::array<double, 5> distortion{};
  ImageModelConfig image;  ///< the image model only
  /// Where the camera's pan/tilt centre sits, from the head position, in the body frame (x
  /// forward, y left, z up) [m]. The paper's cameras sit at the head: zero.
  Vector3d mount_offset = Vector3d::Zero();
  PanTiltLimits limits;

  bool operator==(const StereoCameraConfig&) const = default;
};

/// The paper's cameras: wide 60° / 2 mm, tele 30° / 20 mm, both with a 6 µm pitch.
StereoCameraConfig PaperWideCamera();
StereoCameraConfig PaperTeleCamera();

struct StereoIntrinsics {
  double focal_px = 0.0;     ///< focal length [px]
  double image_size = 0.0;   ///< width = height [px]; principal point at its centre
  double baseline = 0.0;     ///< [m]
  double pixel_sigma = 0.0;  ///< [px]
  double min_depth = 0.0;    ///< [m]
  /// [m] StereoCameraConfig::max_range; infinite where it has none.
  double max_range = std::numeric_limits<double>::infinity();
  /// [m] How far around a feature must be in the image for the camera to measure it, as the
  /// planners assume: 0 for the geometric model's points; the image model's tag
  /// half-diagonal when it plans for whole tags (ImageModelConfig::plan_whole_tags).
  double feature_extent = 0.0;
  /// StereoCameraConfig::mount_offset: where the camera sits, which every model of what it
  /// measures needs beside its optics [m].
  Vector3d mount_offset = Vector3d::Zero();
};

/// Intrinsics from either parametrization. Throws std::invalid_argument naming the camera
/// and the values when the configuration is incomplete, non-physical, or inconsistent
/// (focal length / pitch and resolution disagreeing by more than 1 %).
StereoIntrinsics MakeIntrinsics(const StereoCameraConfig& config);

/// The image's width = height in whole pixels: every column the field of view touches
/// (1 787 for the paper's tele camera, whose field is 1 786.3 px wide); the image model
/// renders this many and the cameras' ROS 2 camera_info says so.
int PixelColumns(const StereoIntrinsics& camera);

/// Pose of the stereo centre's optical frame (z along the view, x right, y down) in W.
struct CameraPose {
  Vector3d p_WC;
  Matrix3d R_WC;
};

/// The camera mounted at `mount_offset` (body frame) from head position `p_WH`, with body
/// heading `heading`, panned by `pan` (+ to the left) and tilted by `tilt` (+ up), both
/// relative to the body [rad]. It turns about its own centre.
CameraPose CameraPoseInWorld(const Vector3d& p_WH, double heading, double pan, double tilt,
                             const Vector3d& mount_offset = Vector3d::Zero());

/// A point's position in the optical frame.
Vector3d ToCamera(const CameraPose& X_WC, const Vector3d& p_W);

/// Pixels (u_left, v_left, u_right, v_right) of a point given in the optical frame; the
/// left camera sits at x = -baseline/2. Requires p_C.z() > 0.
Eigen::Vector4d ProjectStereo(const StereoIntrinsics& camera, const Vector3d& p_C);
/// d ProjectStereo / d p_C: 4x3.
Eigen::Matrix<double, 4, 3> ProjectStereoJacobian(const StereoIntrinsics& camera,
                                                  const Vector3d& p_C);

/// True when both images contain the point, at least `margin_px` inside their borders,
/// it is at least min_depth ahead and at most max_range from the stereo centre. The range
/// does not depend on where the camera points (it turns about that centre).
bool InFieldOfView(const StereoIntrinsics& camera, const Vector3d& p_C, double margin_px = 0.0);

/// Covariance, in W, of the position the stereo pair triangulates for a point at
/// `offset_W` = p_W - p_WC. Line-of-sight model: along the ray, the depth error of
/// disparity d = u_left - u_right, sigma_r = r² sqrt(2) sigma_px / (f b); across it, the
/// error of the mean image position, sigma_perp = r sigma_px / (sqrt(2) f). It is the
/// exact first-order triangulation covariance on the optical axis and depends only on the
/// point's distance and direction, not on where it falls in the image, so a feature's
/// information does not depend on the pan and tilt that see it (docs/model.md).
Matrix3d TriangulationCovarianceWorld(const StereoIntrinsics& camera, const Vector3d& offset_W);

}  // namespace viewplan::core
