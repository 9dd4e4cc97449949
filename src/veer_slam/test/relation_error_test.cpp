// The relation metric: zero for the reference itself, the known error of a disturbed pose;
// a relations file is tied to scans by timestamp and a bad line is named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "veer_slam/relation_error.hpp"

namespace veer::slam {
namespace {

std::vector<Pose2D> path() {
  std::vector<Pose2D> p;
  for (int i = 0; i < 10; ++i) p.push_back({0.5 * i, 0.1 * i, 0.05 * i});
  return p;
}

TEST(RelationError, ZeroOnTheReferenceAndKnownOnADisturbedPose) {
  const auto ref = path();
  const auto rel = relations_from_reference(ref);
  ASSERT_EQ(rel.size(), 9u);
  const RelationError zero = relation_error(ref, rel);
  EXPECT_EQ(zero.relations, 9u);
  EXPECT_NEAR(zero.translation_mean_m, 0.0, 1e-12);
  EXPECT_NEAR(zero.rotation_mean_rad, 0.0, 1e-12);
  // Pose 4 moved 0.1 m along its own x and turned 0.02 rad: relations 3-4 and 4-5 see it.
  auto est = ref;
  est[4] = est[4] * Pose2D{0.1, 0.0, 0.02};
  const RelationError e = relation_error(est, rel);
  EXPECT_NEAR(e.rotation_mean_rad, 2.0 * 0.02 / 9.0, 1e-9);
  EXPECT_NEAR(e.translation_mean_m * 9.0, 0.1 + (Pose2D{0.1, 0.0, 0.02}.inverse() * ref[4].between(ref[5])).between(ref[4].between(ref[5])).norm(), 1e-9);
  EXPECT_GT(e.translation_std_m, 0.0);
}

TEST(RelationError, FileRelationsAreTiedToScansByTime) {
  const std::string file = (std::filesystem::temp_directory_path() / ("veer_relations_" + std::to_string(::getpid()))).string();
  {
    std::ofstream out(file);
    out << "# t1 t2 x y z roll pitch yaw\n"
        << "1.0 2.0 0.5 0.1 0 0 0 0.05\n"
        << "1.0 9.5 1 0 0 0 0 0\n";  // no scan at 9.5 s
  }
  const std::vector<double> stamps{1.0, 2.0005, 3.0};
  std::size_t unmatched = 0;
  const auto rel = read_relations(file, stamps, 1e-3, &unmatched);
  ASSERT_EQ(rel.size(), 1u);
  EXPECT_EQ(unmatched, 1u);
  EXPECT_EQ(rel[0].i, 0u);
  EXPECT_EQ(rel[0].j, 1u);
  EXPECT_DOUBLE_EQ(rel[0].motion.theta, 0.05);
  {
    std::ofstream out(file);
    out << "1.0 2.0 0.5\n";
  }
  try {
    read_relations(file, stamps, 1e-3, &unmatched);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file + ":1: a relation needs 8 numbers: t1 t2 x y z roll pitch yaw");
  }
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace veer::slam
