// The image model's images as ROS 2 messages (services/camera/camera_images.hpp): the raw
// one is the image's pixels row for row, the PNG one decodes to them, and the dump path is
// the one the ROS 2 image test reads (tests/ros2/ros2_listener.cpp).
#include "camera_images.hpp"
#include "png_encoding.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

namespace viewplan::services {
namespace {

// A test card whose rows differ, cut out of a wider image so that its rows are not
// contiguous in memory: a copy that ignores the stride would scramble it.
cv::Mat Card() {
  cv::Mat wide(7, 13, CV_8UC1);
  for (int row = 0; row < wide.rows; ++row) {
    for (int col = 0; col < wide.cols; ++col)
      wide.at<std::uint8_t>(row, col) = static_cast<std::uint8_t>(row * 31 + col);
  }
  return wide(cv::Rect(2, 1, 9, 5));
}

TEST(CameraImages, RawImageIsThePixelsRowByRow) {
  const cv::Mat card = Card();
  ASSERT_FALSE(card.isContinuous());
  const ros::Image image = ros::ImageOf(card, "tele_left_optical", ros::Time{3, 40});
  EXPECT_EQ(image.width, 9u);
  EXPECT_EQ(image.height, 5u);
  EXPECT_EQ(image.step, 9u);
  EXPECT_EQ(image.encoding, "mono8");
  EXPECT_EQ(image.header.frame_id, "tele_left_optical");
  EXPECT_EQ(image.header.stamp.nanosec, 40u);
  ASSERT_EQ(image.data.size(), 45u);
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 9; ++col) {
      EXPECT_EQ(image.data[static_cast<std::size_t>(row * 9 + col)],
                card.at<std::uint8_t>(row, col));
    }
  }
}

TEST(CameraImages, CompressedImageDecodesToThePixels) {
  const cv::Mat card = Card();
  const ros::CompressedImage image =
      ros::CompressedImageOf(EncodePng(card), "wide_right_optical", {});
  EXPECT_EQ(image.format, "mono8; png compressed");
  const cv::Mat back = cv::imdecode(std::vector<std::uint8_t>(image.data.begin(), image.data.end()),
                                    cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(back != card), 0);
}

TEST(CameraImages, APngFileReadsBackToThePixels) {
  const cv::Mat card = Card();
  const std::string path = testing::TempDir() + "/camera_images_test.png";
  WriteFile(EncodePng(card), path);
  const cv::Mat back = ReadPng(path);
  ASSERT_EQ(back.type(), CV_8UC1);
  ASSERT_EQ(back.size(), card.size());
  EXPECT_EQ(cv::countNonZero(back != card), 0);
  EXPECT_THROW(ReadPng(path + ".missing"), std::runtime_error);
}

TEST(CameraImages, OnlyMono8IsTaken) {
  const cv::Mat colour(4, 4, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_THROW(ros::ImageOf(colour, "f", {}), std::invalid_argument);
  EXPECT_THROW(EncodePng(colour), std::invalid_argument);
  EXPECT_THROW(EncodePng(cv::Mat()), std::invalid_argument);
}

TEST(CameraImages, DumpPathNamesCameraInstantAndEye) {
  EXPECT_EQ(ImageDumpPath("d", "tele", 7, true), "d/tele-7-left.png");
  EXPECT_EQ(ImageDumpPath("d", "wide", 0, false), "d/wide-0-right.png");
}

}  // namespace
}  // namespace viewplan::services
