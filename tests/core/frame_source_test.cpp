#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <random>

#include "sources/frame_source.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

class TempFolder {
 public:
  TempFolder()
      : path_(fs::temp_directory_path() / ("fj_src_" + std::to_string(std::random_device{}()))) {
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

cv::Mat numbered(int i, cv::Size size = {64, 48}) {
  return cv::Mat(size, CV_8UC3, cv::Scalar(10 * i, 20, 30));
}

TEST(ImageFolderSource, ReplaysInNameOrderThenEnds) {
  TempFolder dir;
  for (int i : {2, 0, 1})
    cv::imwrite((dir.path() / ("f" + std::to_string(i) + ".png")).string(), numbered(i));
  std::ofstream(dir.path() / "notes.txt") << "ignored";
  auto src = makeImageFolderSource(dir.path(), 5.0, false);
  src->open();
  Frame f;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(src->read(f));
    EXPECT_EQ(f.image.at<cv::Vec3b>(0, 0)[0], 10 * i);
    EXPECT_DOUBLE_EQ(f.timestamp_s, i / 5.0);
  }
  EXPECT_FALSE(src->read(f));
  EXPECT_FALSE(src->isStereo());
}

TEST(ImageFolderSource, LoopsAndSurvivesABadImage) {
  TempFolder dir;
  cv::imwrite((dir.path() / "a.png").string(), numbered(1));
  std::ofstream(dir.path() / "b.png") << "broken";
  auto src = makeImageFolderSource(dir.path(), 10.0, true);
  src->open();
  Frame f;
  ASSERT_TRUE(src->read(f));
  try {
    src->read(f);
    FAIL() << "a corrupt image must be reported";
  } catch (const SourceError& e) {
    EXPECT_EQ(e.code(), SourceError::Code::ReadFailed);
    EXPECT_NE(std::string(e.what()).find("b.png"), std::string::npos);
  }
  ASSERT_TRUE(src->read(f));  // loops back to a.png and goes on
  EXPECT_EQ(f.image.at<cv::Vec3b>(0, 0)[0], 10);
}

TEST(ImageFolderSource, StereoFolders) {
  TempFolder dir;
  fs::create_directories(dir.path() / "left");
  fs::create_directories(dir.path() / "right");
  cv::imwrite((dir.path() / "left" / "0.png").string(), numbered(1));
  cv::imwrite((dir.path() / "right" / "0.png").string(), numbered(2));
  auto src = makeImageFolderSource(dir.path(), 10.0, false);
  src->open();
  EXPECT_TRUE(src->isStereo());
  Frame f;
  ASSERT_TRUE(src->read(f));
  EXPECT_EQ(f.right.at<cv::Vec3b>(0, 0)[0], 20);
}

TEST(ImageFolderSource, MissingOrEmptyFolder) {
  TempFolder dir;
  EXPECT_THROW(makeImageFolderSource(dir.path() / "nope", 10, false)->open(), SourceError);
  try {
    makeImageFolderSource(dir.path(), 10, false)->open();
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(e.code(), SourceError::Code::Empty);
  }
}

TEST(VideoFileSource, ReadsARealVideoAndLoops) {
  TempFolder dir;
  const fs::path file = dir.path() / "clip.avi";
  {
    cv::VideoWriter w(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                      cv::Size(64, 48));
    if (!w.isOpened()) GTEST_SKIP() << "OpenCV cannot write MJPG here";
    for (int i = 0; i < 4; ++i) w.write(numbered(i * 5));
  }
  auto src = makeVideoFileSource(file, true);
  src->open();
  EXPECT_NEAR(src->nominalFps(), 10.0, 0.01);
  Frame f;
  for (int i = 0; i < 6; ++i) {
    ASSERT_TRUE(src->read(f));
    EXPECT_EQ(f.image.size(), cv::Size(64, 48));
  }
  EXPECT_EQ(f.index, 5);
  auto once = makeVideoFileSource(file, false);
  once->open();
  int n = 0;
  while (once->read(f)) ++n;
  EXPECT_EQ(n, 4);
}

TEST(VideoFileSource, MissingAndCorruptFiles) {
  TempFolder dir;
  try {
    makeVideoFileSource(dir.path() / "none.avi", false)->open();
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(e.code(), SourceError::Code::NotFound);
  }
  std::ofstream(dir.path() / "junk.avi") << "not a video at all";
  EXPECT_THROW(makeVideoFileSource(dir.path() / "junk.avi", false)->open(), SourceError);
}

TEST(CameraSource, AbsentCameraIsAClearError) {
  auto cam = makeCameraSource({"/dev/video97", 640, 480, 30});
  try {
    cam->open();
    FAIL();
  } catch (const SourceError& e) {
    EXPECT_EQ(e.code(), SourceError::Code::NotFound);
    EXPECT_NE(std::string(e.what()).find("/dev/video97"), std::string::npos);
  }
  Frame f;
  EXPECT_THROW(cam->read(f), SourceError);
}

TEST(SideBySideSource, SplitsEachFrame) {
  TempFolder dir;
  cv::Mat both(48, 128, CV_8UC3, cv::Scalar(1, 1, 1));
  both(cv::Rect(64, 0, 64, 48)).setTo(cv::Scalar(200, 200, 200));
  cv::imwrite((dir.path() / "0.png").string(), both);
  auto src = makeSideBySideSource(makeImageFolderSource(dir.path(), 10, false));
  src->open();
  EXPECT_TRUE(src->isStereo());
  Frame f;
  ASSERT_TRUE(src->read(f));
  EXPECT_EQ(f.image.cols, 64);
  EXPECT_EQ(f.image.at<cv::Vec3b>(0, 0)[0], 1);
  EXPECT_EQ(f.right.at<cv::Vec3b>(0, 0)[0], 200);
}

}  // namespace
}  // namespace fj::core
