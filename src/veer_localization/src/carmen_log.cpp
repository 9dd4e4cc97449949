#include "veer_localization/carmen_log.hpp"

#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace veer::localization {

namespace {

// Parses every field of `fields` from `first` as a finite double, or says which is bad.
bool parse_doubles(const std::vector<std::string>& fields, std::size_t first, std::size_t count,
                   std::vector<double>& out, std::string& why) {
  out.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::string& f = fields[first + i];
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(f.c_str(), &end);
    if (end == f.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      why = "field " + std::to_string(first + i + 1) + " '" + f + "' is not a number";
      return false;
    }
    out[i] = v;
  }
  return true;
}

bool same_pose(const Pose2D& a, const Pose2D& b) {
  return std::abs(a.x - b.x) < 1e-6 && std::abs(a.y - b.y) < 1e-6 &&
         std::abs(normalize_angle(a.theta - b.theta)) < 1e-6;
}

}  // namespace

CarmenLog read_carmen_log(const std::string& path, const CarmenOptions& options) {
  if (!std::filesystem::exists(path)) throw CarmenError(path + ": no such log file");
  gzFile file = gzopen(path.c_str(), "rb");  // reads plain files unchanged
  if (file == nullptr) throw CarmenError(path + ": cannot open");
  CarmenLog log;
  std::vector<CarmenScan> scans;
  std::size_t flaser_reference_odom = 0;
  std::vector<Pose2D> flaser_odom;
  bool have_odom = false;
  Pose2D last_raw, integrated;
  bool last_was_flaser = false;
  std::string line;
  std::size_t line_no = 0;
  char buf[65536];
  auto issue = [&](const std::string& message) {
    if (options.stop_on_error) {
      gzclose(file);
      throw CarmenError(path + ":" + std::to_string(line_no) + ": " + message);
    }
    log.issues.push_back({line_no, message});
  };
  while (true) {
    line.clear();
    bool got = false;
    while (gzgets(file, buf, sizeof buf) != nullptr) {
      got = true;
      line += buf;
      if (!line.empty() && line.back() == '\n') break;
    }
    if (!got) break;
    ++line_no;
    std::istringstream in(line);
    std::vector<std::string> f;
    for (std::string t; in >> t;) f.push_back(t);
    if (f.empty() || f[0][0] == '#') continue;
    std::vector<double> v;
    std::string why;
    if (f[0] == "ODOM") {
      // ODOM x y theta tv rv accel timestamp host logger_timestamp
      if (f.size() < 8) {
        issue("ODOM needs at least 7 values, has " + std::to_string(f.size() - 1));
        continue;
      }
      if (!parse_doubles(f, 1, 7, v, why)) {
        issue("ODOM: " + why);
        continue;
      }
      const Pose2D raw{v[0], v[1], v[2]};
      ++log.odom_records;
      if (have_odom && last_was_flaser && v[6] == 0.0 && !scans.empty() &&
          same_pose(raw, scans.back().reference)) {
        ++log.anchor_records;  // re-anchored to the corrected pose: not a motion
      } else if (have_odom) {
        const Pose2D step = last_raw.between(raw);
        if (step.norm() > options.max_odom_jump_m ||
            std::abs(step.theta) > options.max_odom_jump_rad) {
          ++log.odom_jumps;
          std::ostringstream m;
          m << "odometry jump of " << step.norm() << " m, " << step.theta
            << " rad between consecutive ODOM records (limits " << options.max_odom_jump_m
            << " m, " << options.max_odom_jump_rad << " rad): step dropped";
          issue(m.str());
        } else {
          integrated = integrated * step;
        }
      }
      have_odom = true;
      last_raw = raw;
      last_was_flaser = false;
    } else if (f[0] == "FLASER") {
      // FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
      if (f.size() < 2) {
        issue("FLASER without a beam count");
        continue;
      }
      char* end = nullptr;
      const long n = std::strtol(f[1].c_str(), &end, 10);
      if (*end != '\0' || n <= 0 || n > 100000) {
        issue("FLASER beam count '" + f[1] + "' is not a positive integer");
        continue;
      }
      const std::size_t need = 2 + static_cast<std::size_t>(n) + 7;
      if (f.size() < need) {
        issue("FLASER with " + std::to_string(n) + " beams needs " + std::to_string(need - 1) +
              " values, has " + std::to_string(f.size() - 1));
        continue;
      }
      if (!parse_doubles(f, 2, static_cast<std::size_t>(n) + 7, v, why)) {
        issue("FLASER: " + why);
        continue;
      }
      CarmenScan s;
      s.line = line_no;
      s.ranges.assign(v.begin(), v.begin() + n);
      s.reference = {v[n], v[n + 1], normalize_angle(v[n + 2])};
      const Pose2D fodom{v[n + 3], v[n + 4], normalize_angle(v[n + 5])};
      s.timestamp = v[n + 6];
      if (same_pose(fodom, s.reference)) ++flaser_reference_odom;
      flaser_odom.push_back(fodom);
      s.odometry = integrated;
      s.has_odometry = have_odom;
      scans.push_back(std::move(s));
      last_was_flaser = true;
    }
    // Other record types (PARAM, SYNC, RLASER, TRUEPOS, NEFF, ...) are skipped.
  }
  const bool read_error = gzeof(file) == 0;
  gzclose(file);
  if (read_error) throw CarmenError(path + ": read error after line " + std::to_string(line_no));
  log.flaser_odometry_is_reference =
      !scans.empty() && flaser_reference_odom * 10 >= scans.size() * 9;
  if (log.odom_records == 0 && !log.flaser_odometry_is_reference) {
    for (std::size_t i = 0; i < scans.size(); ++i) {
      scans[i].odometry = flaser_odom[i];
      scans[i].has_odometry = true;
    }
  }
  log.scans = std::move(scans);
  return log;
}

}  // namespace veer::localization
