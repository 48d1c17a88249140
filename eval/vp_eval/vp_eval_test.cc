#include "eval/vp_eval/vp_eval.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "test_tmp" / "vp_eval" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(VpFile, ReadsThreeUnitDirectionsAndRefusesBadFilesByLine) {
  const fs::path dir = TempDir("files");
  WriteFileAtomic(dir / "a.vp", "1 0 0\n0 0.6 0.8\n\n0 -0.8 0.6\n");
  const auto d = ReadVpFile(dir / "a.vp");
  EXPECT_DOUBLE_EQ(d[1].z(), 0.8);
  EXPECT_DOUBLE_EQ(d[2].y(), -0.8);
  WriteFileAtomic(dir / "two.vp", "1 0 0\n0 1 0\n");
  EXPECT_THROW(ReadVpFile(dir / "two.vp"), Error);
  WriteFileAtomic(dir / "text.vp", "1 0 0\n0 one 0\n0 0 1\n");
  try {
    ReadVpFile(dir / "text.vp");
    ADD_FAILURE() << "accepted a word";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("text.vp:2"), std::string::npos) << e.what();
  }
  WriteFileAtomic(dir / "long.vp", "2 0 0\n0 1 0\n0 0 1\n");
  EXPECT_THROW(ReadVpFile(dir / "long.vp"), Error);
  EXPECT_THROW(ReadVpFile(dir / "missing.vp"), Error);
}

TEST(VpScore, ErrorsAreSignFreeAndNinetyWithoutAFrame) {
  const std::array<Eigen::Vector3d, 3> truth = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                                Eigen::Vector3d::UnitZ()};
  const double c = std::cos(3 * M_PI / 180), s = std::sin(3 * M_PI / 180);
  // Rotated 3 degrees about z, with signs flipped and in another order.
  const std::vector<Eigen::Vector3d> detected = {Eigen::Vector3d(0, 0, -1),
                                                 Eigen::Vector3d(-c, -s, 0),
                                                 Eigen::Vector3d(-s, c, 0)};
  const auto e = DirectionErrorsDeg(truth, detected);
  EXPECT_NEAR(e[0], 3.0, 1e-9);
  EXPECT_NEAR(e[1], 3.0, 1e-9);
  EXPECT_NEAR(e[2], 0.0, 1e-6);
  const auto none = DirectionErrorsDeg(truth, {});
  for (double x : none) EXPECT_EQ(x, 90.0);
}

TEST(VpScore, SummaryByHand) {
  // AA@10 = mean of max(0, 1 - e / 10): (1 + 0.9 + 0.5 + 0 + 0) / 5 = 0.48.
  const AngularSummary s = SummarizeAngularErrors({0.0, 1.0, 5.0, 10.0, 40.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_NEAR(s.aa10, 0.48, 1e-12);
  EXPECT_NEAR(s.mean_deg, 56.0 / 5, 1e-12);
  EXPECT_NEAR(s.median_deg, 5.0, 1e-12);
  EXPECT_NEAR(s.under_2deg, 0.4, 1e-12);
  EXPECT_NEAR(s.under_5deg, 0.4, 1e-12);  // 5 is not under 5
  EXPECT_NEAR(SummarizeAngularErrors({1.0, 3.0}).median_deg, 2.0, 1e-12);
  EXPECT_EQ(SummarizeAngularErrors({}).count, 0);
}

TEST(VpEvalOptions, RefusesPixelMethodsAndUnknownNames) {
  std::string error;
  VpEvalOptions o;
  EXPECT_TRUE(o.Check(&error)) << error;
  o.method = "felzenszwalb";
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("no lines"), std::string::npos) << error;
  o.method = "paper";
  o.lines = "nolines";
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("nolines"), std::string::npos) << error;
}

TEST(VpDataset, AnImageWithoutItsVpIsNamed) {
  const fs::path dir = TempDir("dataset");
  WriteFileAtomic(dir / "a.lines", "0 0 10 10\n");
  WriteFileAtomic(dir / "a.jpg", "not read here");
  try {
    ReadVpDataset(dir);
    ADD_FAILURE() << "accepted an image without .vp";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a.vp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lineseg
