#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system temp dir, removed again when the test ends.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("lineseg_core_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

TEST(FileIo, AtomicWriteLeavesNoTemporaryFiles) {
  const TempDir d("atomic");
  WriteFileAtomic(d / "sub/a.txt", "hello");
  EXPECT_EQ(ReadFile(d / "sub/a.txt"), "hello");
  int files = 0;
  for (const auto& e : fs::directory_iterator(d / "sub")) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(FileIo, ListFilesWithExtensionIsSortedAndFiltered) {
  const TempDir d("list");
  WriteFileAtomic(d / "b.jpg", "x");
  WriteFileAtomic(d / "a.jpg", "x");
  WriteFileAtomic(d / "c.png", "x");
  fs::create_directories(d / "dir.jpg");
  const std::vector<fs::path> files = ListFilesWithExtension(d / "", ".jpg");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "a.jpg");
  EXPECT_EQ(files[1].filename(), "b.jpg");
  EXPECT_TRUE(ListFilesWithExtension(d / "missing", ".jpg").empty());
}

TEST(FileIo, MissingFileNamesThePath) {
  try {
    ReadFile("/nonexistent/lineseg/file.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/lineseg/file.json"), std::string::npos);
  }
}

TEST(JsonIo, MultiPolygonRoundTripsAndRingsAreWrittenClosed) {
  MultiPolygon mp{Polygon{{Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)}, {}}};
  const Json j = ToJson(mp);
  EXPECT_EQ(j[0][0].size(), 4u);  // closed ring: 3 points + repeated first
  const MultiPolygon back = MultiPolygonFromJson(j, "mp");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].outer.size(), 3u);
  EXPECT_EQ(back[0].outer[1], Vec2(4, 0));
}

TEST(JsonIo, MalformedJsonAndWrongSchemaAreReported) {
  const TempDir d("json");
  WriteFileAtomic(d / "bad.json", "{ \"a\": ");
  EXPECT_THROW(ReadJsonFile(d / "bad.json"), Error);
  const Json j = {{"schema", "other/2"}};
  try {
    RequireSchema(j, "lineseg.gt/1", d / "x.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("other/2"), std::string::npos);
  }
}

TEST(ImageIo, SixteenBitPngRoundTrips) {
  const TempDir d("image");
  cv::Mat ids(5, 7, CV_16U);
  for (int y = 0; y < ids.rows; ++y)
    for (int x = 0; x < ids.cols; ++x) ids.at<uint16_t>(y, x) = static_cast<uint16_t>(1000 * y + x);
  WriteImage(d / "ids.png", ids);
  const cv::Mat back = ReadImage(d / "ids.png");
  ASSERT_EQ(back.type(), CV_16U);
  EXPECT_EQ(cv::norm(ids, back, cv::NORM_INF), 0.0);
}

TEST(ImageIo, ColourChannelOrderIsBgrInMemory) {
  const TempDir d("colour");
  cv::Mat img(4, 4, CV_8UC3, cv::Scalar(255, 0, 0));  // pure blue in BGR
  WriteImage(d / "blue.png", img);
  const cv::Mat back = ReadImage(d / "blue.png");
  ASSERT_EQ(back.type(), CV_8UC3);
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
}

TEST(ImageIo, NotAnImageIsAnError) {
  const TempDir d("notimage");
  WriteFileAtomic(d / "x.png", "this is not a png");
  EXPECT_THROW(ReadImage(d / "x.png"), Error);
}

}  // namespace
}  // namespace lineseg
