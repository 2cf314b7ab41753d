#include "viewplan/imaging/tag_detector.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tagStandard41h12.h>
#include <stdexcept>

namespace viewplan::imaging {

struct TagDetector::Library {
  apriltag_family_t* family = tagStandard41h12_create();
  apriltag_detector_t* detector = apriltag_detector_create();
  explicit Library(const core::ImageModelConfig& settings) {
    apriltag_detector_add_family_bits(detector, family, 2);
    detector->nthreads = 1;
    detector->quad_decimate = static_cast<float>(settings.decimate);
    detector->qtp.min_white_black_diff = static_cast<int>(settings.min_contrast);
    detector->quad_sigma = 0.0F;
    detector->refine_edges = true;
  }
  ~Library() {
    apriltag_detector_destroy(detector);
    tagStandard41h12_destroy(family);
  }
};

TagDetector::TagDetector(const core::ImageModelConfig& settings)
    : library_(std::make_unique<Library>(settings)) {}
TagDetector::~TagDetector() = default;

std::vector<TagDetection> TagDetector::Detect(const cv::Mat& image) const {
  if (image.type() != CV_8UC1)
    throw std::invalid_argument("TagDetector: needs an 8-bit grey image");
  // libapriltag reads rows `stride` bytes apart: an OpenCV region of interest needs no copy.
  image_u8_t view{image.cols, image.rows, static_cast<int32_t>(image.step[0]), image.data};
  zarray_t* found = apriltag_detector_detect(library_->detector, &view);
  std::vector<TagDetection> detections;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* tag = nullptr;
    zarray_get(found, i, &tag);
    TagDetection detection;
    detection.id = tag->id;
    detection.hamming = tag->hamming;
    detection.decision_margin = tag->decision_margin;
    // libapriltag puts a pixel's centre at +0.5 (its maintainers, AprilRobotics/apriltag
    // issue 121); OpenCV, and this project, at the integer.
    for (int k = 0; k < 4; ++k) detection.corners[k] = {tag->p[k][0] - 0.5, tag->p[k][1] - 0.5};
    detections.push_back(detection);
  }
  apriltag_detections_destroy(found);
  return detections;
}

}  // namespace viewplan::imaging
