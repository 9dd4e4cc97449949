#include "veer_localization/replay_output.hpp"

#include <zlib.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace veer::localization {

namespace {

void put_u32(std::string& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}

void chunk(std::ofstream& out, const char* type, const std::string& data) {
  std::string c;
  put_u32(c, static_cast<uint32_t>(data.size()));
  std::string body(type, 4);
  body += data;
  c += body;
  put_u32(c, static_cast<uint32_t>(
                 crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size())));
  out.write(c.data(), static_cast<std::streamsize>(c.size()));
}

void plot(RgbImage& img, const OccupancyMap& map, const Pose2D& p, uint8_t r, uint8_t g,
          uint8_t b) {
  int mx, my;
  map.world_to_cell(p.x, p.y, mx, my);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = mx + dx, row = map.height - 1 - (my + dy);
      if (x < 0 || x >= img.width || row < 0 || row >= img.height) continue;
      uint8_t* px = &img.rgb[(static_cast<std::size_t>(row) * img.width + x) * 3];
      px[0] = r;
      px[1] = g;
      px[2] = b;
    }
  }
}

void polyline(RgbImage& img, const OccupancyMap& map, const std::vector<Pose2D>& poses,
              uint8_t r, uint8_t g, uint8_t b) {
  for (std::size_t i = 0; i + 1 < poses.size(); ++i) {
    const double len = std::hypot(poses[i + 1].x - poses[i].x, poses[i + 1].y - poses[i].y);
    const int steps = std::max(1, static_cast<int>(len / (map.resolution * 0.5)));
    for (int k = 0; k <= steps; ++k) {
      const double a = static_cast<double>(k) / steps;
      plot(img, map,
           {poses[i].x + a * (poses[i + 1].x - poses[i].x),
            poses[i].y + a * (poses[i + 1].y - poses[i].y), 0.0},
           r, g, b);
    }
  }
}

}  // namespace

void write_png(const RgbImage& image, const std::string& path) {
  std::string raw;
  raw.reserve(static_cast<std::size_t>(image.height) * (image.width * 3 + 1));
  for (int row = 0; row < image.height; ++row) {
    raw.push_back('\0');  // filter: none
    raw.append(reinterpret_cast<const char*>(&image.rgb[static_cast<std::size_t>(row) *
                                                        image.width * 3]),
               static_cast<std::size_t>(image.width) * 3);
  }
  uLongf size = compressBound(raw.size());
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 6) != Z_OK) {
    throw std::runtime_error(path + ": PNG compression failed");
  }
  z.resize(size);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out.write("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32(ihdr, static_cast<uint32_t>(image.width));
  put_u32(ihdr, static_cast<uint32_t>(image.height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit, RGB, deflate, no filter, no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", z);
  chunk(out, "IEND", "");
  if (!out) throw std::runtime_error(path + ": write failed");
}

RgbImage render_map(const OccupancyMap& map, const std::vector<Pose2D>& estimate,
                    const std::vector<Pose2D>& reference) {
  RgbImage img;
  img.width = map.width;
  img.height = map.height;
  img.rgb.assign(static_cast<std::size_t>(map.width) * map.height * 3, 205);
  for (int my = 0; my < map.height; ++my) {
    for (int mx = 0; mx < map.width; ++mx) {
      const int v = map.at(mx, my);
      const uint8_t g = v < 0 ? 205 : static_cast<uint8_t>(254 - v * 254 / 100);
      uint8_t* px = &img.rgb[(static_cast<std::size_t>(map.height - 1 - my) * map.width + mx) * 3];
      px[0] = px[1] = px[2] = g;
    }
  }
  polyline(img, map, reference, 40, 90, 230);
  polyline(img, map, estimate, 220, 30, 30);
  return img;
}

void write_trajectory_csv(const std::string& path, const std::vector<double>& timestamps,
                          const std::vector<Pose2D>& estimate,
                          const std::vector<Pose2D>& reference,
                          const std::vector<Pose2D>& odometry) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "scan,timestamp,x,y,theta,ref_x,ref_y,ref_theta,odom_x,odom_y,odom_theta\n"
      << std::setprecision(9);
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    const Pose2D& e = estimate[i];
    const Pose2D r = i < reference.size() ? reference[i] : Pose2D{};
    const Pose2D o = i < odometry.size() ? odometry[i] : Pose2D{};
    out << i << "," << (i < timestamps.size() ? timestamps[i] : 0.0) << "," << e.x << "," << e.y
        << "," << e.theta << "," << r.x << "," << r.y << "," << r.theta << "," << o.x << ","
        << o.y << "," << o.theta << "\n";
  }
}

void write_error_json(const std::string& path, const TrajectoryError& error, std::size_t scans,
                      const nlohmann::json& extra) {
  nlohmann::json j = extra.is_object() ? extra : nlohmann::json::object();
  j["ate_rmse_m"] = error.ate_rmse_m;
  j["ate_max_m"] = error.ate_max_m;
  j["rpe_trans_m"] = error.rpe_trans_m;
  j["rpe_rot_rad"] = error.rpe_rot_rad;
  j["rpe_trans_pairs"] = error.rpe_trans_pairs;
  j["rpe_rot_pairs"] = error.rpe_rot_pairs;
  j["scans"] = scans;
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace veer::localization
