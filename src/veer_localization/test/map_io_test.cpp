// Map files: save then load gives the map back; trinary and scale modes; clear errors for a
// missing image, an unreadable or truncated PGM, and a YAML without resolution or origin.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "synthetic_world.hpp"
#include "veer_localization/map_io.hpp"

namespace veer::localization {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("veer_map_io_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::string& yaml) {
  try {
    load_map(yaml);
  } catch (const MapError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MapIo, SaveLoadRoundTrip) {
  OccupancyMap m = test::room_map(0.1);
  m.origin = {-1.25, 3.5, 0.0};
  m.data[5] = -1;
  m.data[6] = 50;  // between the thresholds: saved as unknown
  const fs::path d = temp_dir("round");
  save_map(m, (d / "room").string());
  ASSERT_TRUE(fs::exists(d / "room.pgm"));
  const MapMetadata meta = load_map_metadata((d / "room.yaml").string());
  EXPECT_EQ(meta.image, "room.pgm");  // relative to the YAML
  EXPECT_EQ(meta.mode, MapMode::kTrinary);
  EXPECT_DOUBLE_EQ(meta.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(meta.free_thresh, 0.196);  // so that grey 205 loads back as unknown
  const OccupancyMap back = load_map((d / "room.yaml").string());
  EXPECT_EQ(back.width, m.width);
  EXPECT_EQ(back.height, m.height);
  EXPECT_DOUBLE_EQ(back.resolution, 0.1);
  EXPECT_DOUBLE_EQ(back.origin.x, -1.25);
  EXPECT_DOUBLE_EQ(back.origin.y, 3.5);
  int mismatches = 0;
  for (std::size_t i = 0; i < m.data.size(); ++i) {
    const int expect = m.data[i] == 50 ? -1 : m.data[i];
    if (back.data[i] != expect) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0);
  // Row order: the PGM's top row is the map's last row.
  const GrayImage img = read_pgm((d / "room.pgm").string());
  EXPECT_EQ(img.pixels[static_cast<std::size_t>(img.height - 1) * img.width + 5], 205);
}

TEST(MapIo, TrinaryAndScaleModes) {
  const fs::path d = temp_dir("modes");
  GrayImage img{4, 1, {0, 100, 200, 254}};
  write_pgm(img, (d / "m.pgm").string());
  auto yaml = [&](const std::string& mode, int negate) {
    std::ofstream(d / "m.yaml") << "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: "
                                << negate << "\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: "
                                << mode << "\n";
    return load_map((d / "m.yaml").string());
  };
  const OccupancyMap t = yaml("trinary", 0);
  // occupancy (255 - p) / 255: 1.0, 0.61, 0.22, 0.004
  EXPECT_EQ(t.data, (std::vector<int8_t>{100, -1, -1, 0}));
  const OccupancyMap s = yaml("scale", 0);
  EXPECT_EQ(s.data[0], 100);
  EXPECT_EQ(s.data[3], 0);
  EXPECT_EQ(s.data[1], static_cast<int8_t>(1 + std::lround(98.0 * (155.0 / 255 - 0.196) / (0.65 - 0.196))));
  EXPECT_GT(s.data[1], s.data[2]);
  EXPECT_GT(s.data[2], 0);
  const OccupancyMap n = yaml("trinary", 1);  // negated: white is occupied
  EXPECT_EQ(n.data, (std::vector<int8_t>{0, -1, 100, 100}));
}

TEST(MapIo, ClearErrors) {
  const fs::path d = temp_dir("errors");
  std::ofstream(d / "noimage.yaml") << "image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  EXPECT_NE(error_of((d / "noimage.yaml").string()).find("does not exist"), std::string::npos);

  std::ofstream(d / "bad.pgm") << "this is not an image";
  std::ofstream(d / "bad.yaml") << "image: bad.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  EXPECT_NE(error_of((d / "bad.yaml").string()).find("not a PGM"), std::string::npos)
      << error_of((d / "bad.yaml").string());

  std::ofstream(d / "short.pgm", std::ios::binary) << "P5\n10 10\n255\n" << std::string(50, 'x');
  std::ofstream(d / "short.yaml") << "image: short.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const std::string truncated = error_of((d / "short.yaml").string());
  EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("10x10"), std::string::npos) << truncated;

  // The image does not match its header: more data than it says, a bad or out-of-range
  // ASCII pixel, a size past any map.
  std::ofstream(d / "long.pgm", std::ios::binary) << "P5\n2 2\n255\n" << std::string(8, 'x');
  std::ofstream(d / "long.yaml") << "image: long.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const std::string too_long = error_of((d / "long.yaml").string());
  EXPECT_NE(too_long.find("2x2 (4 bytes) but 4 more bytes follow"), std::string::npos) << too_long;
  std::ofstream(d / "ascii.pgm") << "P2\n2 2\n255\n0 254 300 0\n";
  std::ofstream(d / "ascii.yaml") << "image: ascii.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  const std::string range = error_of((d / "ascii.yaml").string());
  EXPECT_NE(range.find("pixel 2 is '300'"), std::string::npos) << range;
  std::ofstream(d / "word.pgm") << "P2\n2 1\n255\n0 grey\n";
  std::ofstream(d / "word.yaml") << "image: word.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  EXPECT_NE(error_of((d / "word.yaml").string()).find("pixel 1 is 'grey'"), std::string::npos);
  std::ofstream(d / "extra.pgm") << "P2\n2 1\n255\n0 254 7\n";
  std::ofstream(d / "extra.yaml") << "image: extra.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  EXPECT_NE(error_of((d / "extra.yaml").string()).find("more values follow ('7')"),
            std::string::npos);
  std::ofstream(d / "huge.pgm", std::ios::binary) << "P5\n100000 100000\n255\n";
  std::ofstream(d / "huge.yaml") << "image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  EXPECT_NE(error_of((d / "huge.yaml").string()).find("more than the"), std::string::npos);
  // A trailing newline after a binary raster is fine.
  std::ofstream(d / "nl.pgm", std::ios::binary) << "P5\n2 1\n255\n" << std::string(2, '\xfe') << "\n";
  std::ofstream(d / "nl.yaml") << "image: nl.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  EXPECT_EQ(load_map((d / "nl.yaml").string()).width, 2);

  write_pgm(GrayImage{2, 2, {0, 0, 0, 0}}, (d / "ok.pgm").string());
  std::ofstream(d / "nores.yaml") << "image: ok.pgm\norigin: [0, 0, 0]\n";
  EXPECT_NE(error_of((d / "nores.yaml").string()).find("no 'resolution'"), std::string::npos);
  std::ofstream(d / "noorigin.yaml") << "image: ok.pgm\nresolution: 0.05\n";
  EXPECT_NE(error_of((d / "noorigin.yaml").string()).find("no 'origin'"), std::string::npos);
  std::ofstream(d / "badmode.yaml") << "image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n";
  EXPECT_NE(error_of((d / "badmode.yaml").string()).find("fancy"), std::string::npos);
  std::ofstream(d / "thresh.yaml")
      << "image: ok.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: 0.1\nfree_thresh: 0.5\n";
  EXPECT_NE(error_of((d / "thresh.yaml").string()).find("free_thresh"), std::string::npos);
  EXPECT_NE(error_of((d / "absent.yaml").string()).find("no such map file"), std::string::npos);
}

}  // namespace
}  // namespace veer::localization
