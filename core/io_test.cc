#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/png_encode.h"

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

TEST(FileIo, LowercaseExtensionKeepsTheDotAndOnlyTheLastOne) {
  EXPECT_EQ(LowercaseExtension("photos/P1020177.JPG"), ".jpg");
  EXPECT_EQ(LowercaseExtension("a.b/C.Tar.Gz"), ".gz");
  EXPECT_EQ(LowercaseExtension("dir.PNG/noext"), "");
  EXPECT_EQ(LowercaseExtension(".hidden"), "");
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

// Returns the Error message of f(), or "" when f() does not throw Error.
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(JsonIo, DeepNestingIsRefusedByDepthWithAShortMessage) {
  const TempDir d("deep");
  // 100 000 nested arrays crashed the reader (stack overflow while echoing the value).
  WriteFileAtomic(d / "deep.json", "{\"a\": " + std::string(100000, '[') + "]}");
  const std::string why = ErrorOf([&] { ReadJsonFile(d / "deep.json"); });
  EXPECT_NE(why.find("deep.json"), std::string::npos) << why;
  EXPECT_NE(why.find("nested deeper than 100 levels at a[0][0]"), std::string::npos) << why;
  EXPECT_LT(why.size(), 400u);
  // kMaxJsonDepth levels are still read.
  const std::string ok = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_EQ(ParseJson(ok, "ok").dump(), ok);
  const std::string deeper = "[" + ok + "]";
  EXPECT_NE(ErrorOf([&] { ParseJson(deeper, "x"); }), "");
  nlohmann::json j;
  EXPECT_NE(ErrorOf([&] { TryParseJson(deeper, "--set a.b", &j); }).find("--set a.b"),
            std::string::npos);
}

TEST(JsonIo, NumberBeyondADoubleNamesFileAndField) {
  const TempDir d("overflow");
  WriteFileAtomic(d / "big.json", "{\"lighting\": {\"lamps\": [{\"x\": 1}, {\"x\": 1e309}]}}");
  const std::string why = ErrorOf([&] { ReadJsonFile(d / "big.json"); });
  EXPECT_NE(why.find("big.json: lighting.lamps[1].x = 1e309 is beyond the range of a double"),
            std::string::npos)
      << why;
  nlohmann::json j;
  EXPECT_NE(ErrorOf([&] { TryParseJson("-1e400", "--set a.b", &j); }).find("--set a.b"),
            std::string::npos);
  // Not JSON at all: TryParseJson says so without throwing (a bare --set word).
  EXPECT_FALSE(TryParseJson("fld", "--set lines.source", &j));
  EXPECT_TRUE(TryParseJson("[1, 2.5]", "x", &j));
  EXPECT_EQ(j, nlohmann::json::parse("[1, 2.5]"));
}

TEST(JsonIo, ExcerptsAreShortWhateverTheValue) {
  nlohmann::json big = nlohmann::json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  const std::string e = JsonExcerpt(big);
  EXPECT_LE(e.size(), 64u);
  EXPECT_EQ(e.substr(0, 7), "[0,1,2,");
  EXPECT_EQ(e.substr(e.size() - 3), "...");
  EXPECT_EQ(JsonExcerpt(nlohmann::json::parse(R"({"a":[1,2],"b":"c"})")), R"({"a":[1,2],"b":"c"})");
  EXPECT_LE(JsonExcerpt(std::string(10000, 'x')).size(), 70u);
  // Bytes that are not UTF-8 (found by fuzz/options: a --set value of raw bytes) and a long
  // string cut inside a two-byte character: replaced by U+FFFD, never json's type_error.
  const std::string raw = JsonExcerpt(std::string("a\xCB\xF5" "b"));
  EXPECT_EQ(raw.substr(0, 2), "\"a");
  EXPECT_EQ(raw.substr(raw.size() - 2), "b\"");
  EXPECT_NE(raw.find("\xEF\xBF\xBD"), std::string::npos) << raw;  // U+FFFD
  EXPECT_EQ(raw.find('\xCB'), std::string::npos) << raw;
  std::string accents;
  for (int i = 0; i < 5000; ++i) accents += "\xC3\xA9";  // U+00E9, two bytes each
  EXPECT_NO_THROW(JsonExcerpt(accents));
  EXPECT_NO_THROW(JsonExcerpt(nlohmann::json{{std::string("k\xFF"), 1}}));
}

TEST(JsonIo, CoordinatesOutsideTheLimitAreRefused) {
  EXPECT_NE(ErrorOf([] { Vec2FromJson(nlohmann::json::parse("[1e300, 0]"), "objects[0]"); })
                .find("objects[0]: coordinate 1e+300 is outside"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { LineSegmentFromJson(nlohmann::json::parse("[0, 0, 0, -2e7]"), "l"); }),
            "");
  EXPECT_EQ(Vec2FromJson(nlohmann::json::parse("[-1e6, 3]"), "p"), Vec2(-1e6, 3));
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

// The libdeflate PNG encoder (core/png_encode.h) is lossless for every type it writes,
// with the Up filter's wrap-around (a sample below the one above it), odd sizes, a
// non-continuous view; and OpenCV's own decoder (libpng) reads the same samples.
TEST(ImageIo, PngEncoderRoundTripsEveryTypeExactly) {
  const TempDir d("png");
  cv::RNG rng(7);
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) {
    cv::Mat big(13, 18, type);
    rng.fill(big, cv::RNG::UNIFORM, 0, CV_MAT_DEPTH(type) == CV_16U ? 65536 : 256);
    const cv::Mat image = big(cv::Rect(1, 2, 11, 9));  // not continuous
    const fs::path file = d / ("t" + std::to_string(type) + ".png");
    WriteImage(file, image);
    const cv::Mat back = ReadImage(file);
    ASSERT_EQ(back.type(), type) << type;
    EXPECT_EQ(cv::norm(image, back, cv::NORM_INF), 0.0) << type;
    const std::string bytes = ReadFile(file);
    const std::vector<uchar> buffer(bytes.begin(), bytes.end());
    const cv::Mat by_libpng = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(by_libpng.type(), type) << type;
    EXPECT_EQ(cv::norm(image, by_libpng, cv::NORM_INF), 0.0) << type;
  }
  EXPECT_THROW(EncodePng(cv::Mat(2, 2, CV_32F)), Error);
  EXPECT_THROW(EncodePng(cv::Mat(2, 2, CV_8UC2)), Error);
  EXPECT_THROW(EncodePng(cv::Mat()), Error);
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

// A textured 64x48 image (so that JPEG has something to encode in every row).
cv::Mat Texture() {
  cv::Mat img(48, 64, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  return img;
}

TEST(ImageIo, TruncatedJpegIsRefusedByName) {
  const TempDir d("truncated");
  WriteImage(d / "full.jpg", Texture());
  const std::string bytes = ReadFile(d / "full.jpg");
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(ReadImage(d / "full.jpg").size(), cv::Size(64, 48));
  WriteFileAtomic(d / "half.jpg", bytes.substr(0, bytes.size() / 2));
  const std::string why = ErrorOf([&] { ReadImage(d / "half.jpg"); });
  EXPECT_NE(why.find("half.jpg"), std::string::npos) << why;
}

// A smooth image's JPEG cut anywhere inside its scan: libjpeg only warns and fills the rows,
// so the missing end marker is what names it (ci/batch_load.py found a 1.8 KB one accepted).
// Bytes appended after the end marker (some cameras do) are still read.
TEST(ImageIo, JpegCutAnywhereInItsScanIsRefused) {
  const TempDir d("cut");
  cv::Mat smooth(48, 64, CV_8UC3, cv::Scalar(90, 140, 200));
  cv::rectangle(smooth, cv::Rect(10, 8, 30, 20), cv::Scalar(20, 60, 30), cv::FILLED);
  WriteImage(d / "full.jpg", smooth);
  const std::string bytes = ReadFile(d / "full.jpg");
  const size_t sos = bytes.rfind("\xFF\xDA");
  ASSERT_NE(sos, std::string::npos);
  int refused = 0, cuts = 0;
  for (size_t cut = sos + 4; cut + 2 <= bytes.size(); cut += 7) {
    WriteFileAtomic(d / "cut.jpg", bytes.substr(0, cut));
    ++cuts;
    refused += ErrorOf([&] { ReadImage(d / "cut.jpg"); }).find("cut.jpg") != std::string::npos;
  }
  EXPECT_EQ(refused, cuts);
  WriteFileAtomic(d / "trailing.jpg", bytes + "camera data");
  EXPECT_EQ(ReadImage(d / "trailing.jpg").size(), cv::Size(64, 48));
}

TEST(ImageIo, AlphaIsDroppedNotPremultiplied) {
  const TempDir d("alpha");
  cv::Mat bgra(4, 4, CV_8UC4, cv::Scalar(40, 120, 200, 0));  // fully transparent
  bgra.at<cv::Vec4b>(1, 1) = cv::Vec4b(10, 20, 30, 128);
  WriteImage(d / "rgba.png", bgra);
  const cv::Mat back = ReadImage(d / "rgba.png");
  ASSERT_EQ(back.type(), CV_8UC4);
  EXPECT_EQ(back.at<cv::Vec4b>(0, 0), cv::Vec4b(40, 120, 200, 0));
  const cv::Mat bgr = ToBgr8(back);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(40, 120, 200));
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 1), cv::Vec3b(10, 20, 30));
}

TEST(ImageIo, AFolderIsNamedAsAFolder) {
  const TempDir d("folder");
  fs::create_directories(d / "photo.png");
  EXPECT_NE(ErrorOf([&] { ReadImage(d / "photo.png"); }).find("found a folder"),
            std::string::npos);
}

TEST(ImageIo, ImagesAboveThePixelLimitAreRefusedFromTheHeader) {
  const TempDir d("huge");
  // A PNG header claiming 20000 x 20000 grey pixels (400 MP) and no pixel data: refused by
  // its size before anything is allocated.
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x4e, 0x20, 0x00, 0x00, 0x4e, 0x20, 0x08, 0x00, 0x00, 0x00,
      0x00, 0xc6, 0x1b, 0x19, 0xe5, 0x00, 0x00, 0x00, 0x08, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01, 0x48, 0x06, 0x89, 0xd2, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  WriteFileAtomic(d / "huge.png", std::string(reinterpret_cast<const char*>(png), sizeof(png)));
  const std::string why = ErrorOf([&] { ReadImage(d / "huge.png"); });
  EXPECT_NE(why.find("huge.png is 20000x20000, above the input limit of 100 megapixels"),
            std::string::npos)
      << why;
}

}  // namespace
}  // namespace lineseg
