#include "veer_localization/map_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace veer::localization {

namespace fs = std::filesystem;

namespace {

// The next whitespace-separated token of a PGM header, skipping '#' comments.
bool next_token(std::istream& in, std::string& token) {
  token.clear();
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (std::isspace(c)) {
      if (!token.empty()) return true;
      continue;
    }
    token.push_back(static_cast<char>(c));
  }
  return !token.empty();
}

int header_int(std::istream& in, const std::string& path, const char* what) {
  std::string t;
  if (!next_token(in, t)) throw MapError(path + ": the PGM header ends before its " + what);
  try {
    std::size_t used = 0;
    const int v = std::stoi(t, &used);
    if (used != t.size() || v <= 0) throw std::invalid_argument(t);
    return v;
  } catch (const std::exception&) {
    throw MapError(path + ": the PGM header's " + what + " '" + t + "' is not a positive integer");
  }
}

}  // namespace

// 2^28 pixels (a 256 MB image, 800 m x 800 m at 5 cm): past it the header is wrong.
constexpr std::size_t kMaxPixels = std::size_t{1} << 28;

GrayImage read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path + ": cannot open the image");
  std::string magic;
  next_token(in, magic);
  if (magic != "P5" && magic != "P2") {
    throw MapError(path + ": not a PGM image (magic '" + magic.substr(0, 8) +
                   "', expected P5 or P2)");
  }
  GrayImage img;
  img.width = header_int(in, path, "width");
  img.height = header_int(in, path, "height");
  const int maxval = header_int(in, path, "maximum value");
  if (maxval > 255) {
    throw MapError(path + ": 16-bit PGM (maximum value " + std::to_string(maxval) +
                   ") is not supported");
  }
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  if (n > kMaxPixels) {
    throw MapError(path + ": the header says " + std::to_string(img.width) + "x" +
                   std::to_string(img.height) + " pixels, more than the " +
                   std::to_string(kMaxPixels) + " a map may have");
  }
  img.pixels.resize(n);
  if (magic == "P5") {
    in.read(reinterpret_cast<char*>(img.pixels.data()), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n) {
      throw MapError(path + ": truncated PGM: the header says " + std::to_string(img.width) + "x" +
                     std::to_string(img.height) + " (" + std::to_string(n) + " bytes) but " +
                     std::to_string(in.gcount()) + " follow");
    }
    // Anything but white space after the raster: the header does not describe the data.
    std::size_t extra = 0;
    for (char ch; in.get(ch);) {
      if (!std::isspace(static_cast<unsigned char>(ch))) ++extra;
    }
    if (extra > 0) {
      throw MapError(path + ": the header says " + std::to_string(img.width) + "x" +
                     std::to_string(img.height) + " (" + std::to_string(n) + " bytes) but " +
                     std::to_string(extra) + " more bytes follow the image");
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      std::string t;
      if (!next_token(in, t)) {
        throw MapError(path + ": truncated PGM: " + std::to_string(i) + " of " +
                       std::to_string(n) + " pixels");
      }
      std::size_t used = 0;
      int v = -1;
      try {
        v = std::stoi(t, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != t.size() || v < 0 || v > maxval) {
        throw MapError(path + ": pixel " + std::to_string(i) + " is '" + t.substr(0, 16) +
                       "', not a value in 0.." + std::to_string(maxval));
      }
      img.pixels[i] = static_cast<uint8_t>(v);
    }
    std::string more;
    if (next_token(in, more)) {
      throw MapError(path + ": the header says " + std::to_string(img.width) + "x" +
                     std::to_string(img.height) + " (" + std::to_string(n) +
                     " pixels) but more values follow ('" + more.substr(0, 16) + "')");
    }
  }
  if (maxval != 255) {
    for (auto& p : img.pixels) p = static_cast<uint8_t>(std::lround(p * 255.0 / maxval));
  }
  return img;
}

void write_pgm(const GrayImage& image, const std::string& path, const std::string& comment) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw MapError(path + ": cannot write the image");
  out << "P5\n";
  if (!comment.empty()) out << "# " << comment << "\n";
  out << image.width << " " << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
  if (!out) throw MapError(path + ": write failed");
}

MapMetadata load_map_metadata(const std::string& yaml_path) {
  if (!fs::exists(yaml_path)) throw MapError(yaml_path + ": no such map file");
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw MapError(yaml_path + ": not valid YAML: " + e.what());
  }
  if (!doc.IsMap()) throw MapError(yaml_path + ": expected a YAML mapping of map fields");
  MapMetadata m;
  auto need = [&](const char* key) {
    if (!doc[key]) throw MapError(yaml_path + ": the map YAML has no '" + key + "'");
    return doc[key];
  };
  try {
    m.image = need("image").as<std::string>();
    m.resolution = need("resolution").as<double>();
    const YAML::Node origin = need("origin");
    if (!origin.IsSequence() || origin.size() != 3) {
      throw MapError(yaml_path + ": 'origin' must be [x, y, yaw]");
    }
    m.origin = {origin[0].as<double>(), origin[1].as<double>(), origin[2].as<double>()};
    if (doc["negate"]) {
      // map_server writes 0 or 1; accept true/false as well.
      const std::string v = doc["negate"].as<std::string>();
      m.negate = v == "1" || v == "true" || v == "True";
      if (!m.negate && v != "0" && v != "false" && v != "False") {
        throw MapError(yaml_path + ": 'negate' must be 0 or 1, not '" + v + "'");
      }
    }
    if (doc["occupied_thresh"]) m.occupied_thresh = doc["occupied_thresh"].as<double>();
    if (doc["free_thresh"]) m.free_thresh = doc["free_thresh"].as<double>();
    if (doc["mode"]) {
      const std::string mode = doc["mode"].as<std::string>();
      if (mode == "trinary") m.mode = MapMode::kTrinary;
      else if (mode == "scale") m.mode = MapMode::kScale;
      else if (mode == "raw") m.mode = MapMode::kRaw;
      else throw MapError(yaml_path + ": unknown mode '" + mode + "' (trinary, scale or raw)");
    }
  } catch (const YAML::Exception& e) {
    throw MapError(yaml_path + ": a map field has the wrong type: " + e.what());
  }
  if (!(m.resolution > 0.0) || !std::isfinite(m.resolution)) {
    throw MapError(yaml_path + ": 'resolution' must be positive");
  }
  if (!std::isfinite(m.origin.x) || !std::isfinite(m.origin.y) || !std::isfinite(m.origin.theta)) {
    throw MapError(yaml_path + ": 'origin' must be finite");
  }
  if (!(m.free_thresh >= 0.0 && m.free_thresh < m.occupied_thresh && m.occupied_thresh <= 1.0)) {
    throw MapError(yaml_path + ": need 0 <= free_thresh < occupied_thresh <= 1");
  }
  if (m.image.empty()) throw MapError(yaml_path + ": 'image' is empty");
  return m;
}

OccupancyMap load_map(const std::string& yaml_path) {
  const MapMetadata meta = load_map_metadata(yaml_path);
  fs::path image = meta.image;
  if (image.is_relative()) image = fs::path(yaml_path).parent_path() / image;
  if (!fs::exists(image)) {
    throw MapError(yaml_path + ": its image '" + image.string() + "' does not exist");
  }
  GrayImage img;
  try {
    img = read_pgm(image.string());
  } catch (const MapError& e) {
    throw MapError(yaml_path + ": its image is unreadable: " + e.what());
  }
  OccupancyMap map;
  map.resolution = meta.resolution;
  map.origin = meta.origin;
  map.width = img.width;
  map.height = img.height;
  map.data.resize(img.pixels.size());
  for (int row = 0; row < img.height; ++row) {
    const int my = img.height - 1 - row;  // the image's top row is the map's last
    for (int mx = 0; mx < img.width; ++mx) {
      const uint8_t pixel = img.pixels[static_cast<std::size_t>(row) * img.width + mx];
      int8_t& out = map.data[static_cast<std::size_t>(my) * img.width + mx];
      if (meta.mode == MapMode::kRaw) {
        out = pixel > 100 ? int8_t{-1} : static_cast<int8_t>(pixel);
        continue;
      }
      const double occ = meta.negate ? pixel / 255.0 : (255.0 - pixel) / 255.0;
      if (occ > meta.occupied_thresh) {
        out = 100;
      } else if (occ < meta.free_thresh) {
        out = 0;
      } else if (meta.mode == MapMode::kScale) {
        const double r = (occ - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh);
        out = static_cast<int8_t>(1 + std::lround(98.0 * r));
      } else {
        out = -1;
      }
    }
  }
  return map;
}

void save_map(const OccupancyMap& map, const std::string& base, double occupied_thresh,
              double free_thresh) {
  if (map.empty()) throw MapError(base + ": the map is empty, nothing to save");
  if (map.data.size() != static_cast<std::size_t>(map.width) * map.height) {
    throw MapError(base + ": the map's data does not match its size");
  }
  const fs::path yaml_path = base + ".yaml", pgm_path = base + ".pgm";
  if (yaml_path.has_parent_path() && !fs::exists(yaml_path.parent_path())) {
    throw MapError(base + ": the folder '" + yaml_path.parent_path().string() +
                   "' does not exist");
  }
  GrayImage img;
  img.width = map.width;
  img.height = map.height;
  img.pixels.resize(map.data.size());
  const double occ = occupied_thresh * 100.0, fre = free_thresh * 100.0;
  for (int my = 0; my < map.height; ++my) {
    const int row = map.height - 1 - my;
    for (int mx = 0; mx < map.width; ++mx) {
      const int v = map.at(mx, my);
      uint8_t pixel = 205;
      if (v >= 0 && v <= fre) pixel = 254;
      else if (v >= occ) pixel = 0;
      img.pixels[static_cast<std::size_t>(row) * map.width + mx] = pixel;
    }
  }
  std::ostringstream comment;
  comment << "CREATOR: veer_localization " << map.resolution << " m/pix";
  write_pgm(img, pgm_path.string(), comment.str());
  std::ofstream y(yaml_path);
  if (!y) throw MapError(yaml_path.string() + ": cannot write");
  y.precision(9);
  y << "image: " << pgm_path.filename().string() << "\n"
    << "mode: trinary\n"
    << "resolution: " << map.resolution << "\n"
    << "origin: [" << map.origin.x << ", " << map.origin.y << ", " << map.origin.theta << "]\n"
    << "negate: 0\n"
    << "occupied_thresh: " << occupied_thresh << "\n"
    << "free_thresh: " << free_thresh << "\n";
  if (!y) throw MapError(yaml_path.string() + ": write failed");
}

}  // namespace veer::localization
