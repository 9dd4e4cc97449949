// GlobalSlam::save and GlobalSlam::load: the pose graph file.
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "veer_slam/global_slam.hpp"

namespace veer::slam {

namespace {

constexpr const char* kMagic = "veer_pose_graph";
constexpr uint32_t kEndMarker = 0x454e4421;  // "END!"
constexpr std::size_t kMaxCount = std::size_t{1} << 31;

class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void pose(const Pose2D& p) {
    put(p.x);
    put(p.y);
    put(p.theta);
  }
  template <typename T>
  void vec(const std::vector<T>& v) {
    put(static_cast<uint64_t>(v.size()));
    if (!v.empty()) out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }

 private:
  std::ostream& out_;
};

class Reader {
 public:
  Reader(std::istream& in, const std::string& path) : in_(in), path_(path) {}
  template <typename T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    T v{};
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    if (!in_) fail(std::string("truncated in ") + what);
    return v;
  }
  Pose2D pose(const char* what) {
    Pose2D p;
    p.x = get<double>(what);
    p.y = get<double>(what);
    p.theta = get<double>(what);
    return p;
  }
  std::size_t count(const char* what) {
    const auto n = get<uint64_t>(what);
    if (n > kMaxCount) fail(std::string("implausible count ") + std::to_string(n) + " of " + what);
    return static_cast<std::size_t>(n);
  }
  template <typename T>
  std::vector<T> vec(const char* what) {
    std::vector<T> v(count(what));
    if (!v.empty()) in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
    if (!in_) fail(std::string("truncated in ") + what);
    return v;
  }
  [[noreturn]] void fail(const std::string& why) const {
    std::ostringstream m;
    m << path_ << ": " << why << " (at byte " << offset() << ")";
    throw std::runtime_error(m.str());
  }

 private:
  long long offset() const {
    auto& in = const_cast<std::istream&>(in_);
    in.clear();
    return static_cast<long long>(in.tellg());
  }
  std::istream& in_;
  const std::string& path_;
};

void write_grid(Writer& w, const LogOddsGrid& g) {
  w.put(g.resolution());
  w.put(static_cast<int32_t>(g.width()));
  w.put(static_cast<int32_t>(g.height()));
  w.put(g.origin().x());
  w.put(g.origin().y());
  w.vec(g.cells());
  w.vec(g.touched());
}

LogOddsGrid read_grid(Reader& r) {
  const double res = r.get<double>("a grid's resolution");
  const int32_t width = r.get<int32_t>("a grid's width"), height = r.get<int32_t>("a grid's height");
  const double ox = r.get<double>("a grid's origin"), oy = r.get<double>("a grid's origin");
  auto cells = r.vec<float>("a grid's cells");
  auto touched = r.vec<uint8_t>("a grid's known cells");
  if (!(res > 0.0) || width <= 0 || height <= 0 ||
      cells.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) ||
      touched.size() != cells.size()) {
    r.fail("a grid's size does not match its cells");
  }
  return LogOddsGrid(res, width, height, {ox, oy}, std::move(cells), std::move(touched));
}

}  // namespace

void GlobalSlam::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << kMagic << " " << kFileVersion << "\n";
  Writer w(out);
  w.put(static_cast<uint64_t>(submaps_.size()));
  for (std::size_t i = 0; i < submaps_.size(); ++i) {
    const SubmapEntry& e = submaps_[i];
    const Submap& s = *e.submap;
    w.put(static_cast<int32_t>(s.id()));
    w.pose(s.local_pose());
    w.pose(graph_.submap_pose(static_cast<int>(i)));
    w.put(static_cast<int32_t>(s.num_scans()));
    w.put(e.first_travel);
    w.put(e.last_travel);
    w.vec(e.tie_travel);
    w.put(static_cast<uint32_t>(s.levels().size()));
    for (const LogOddsGrid& g : s.levels()) {
      write_grid(w, s.finished() ? g : g.cropped(g.known_min(), g.known_max()));
    }
  }
  w.put(static_cast<uint64_t>(nodes_.size()));
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& n = nodes_[i];
    w.pose(n.local_pose);
    w.pose(graph_.node_pose(static_cast<int>(i)));
    w.put(n.travel);
    std::vector<int32_t> ids(n.submaps.begin(), n.submaps.end());
    w.vec(ids);
    w.vec(n.points);
  }
  w.put(static_cast<uint64_t>(graph_.constraints().size()));
  for (const PoseConstraint& c : graph_.constraints()) {
    w.put(static_cast<uint8_t>(c.kind));
    w.put(static_cast<int32_t>(c.from));
    w.put(static_cast<int32_t>(c.to));
    w.pose(c.relative);
    w.put(c.translation_weight);
    w.put(c.rotation_weight);
    w.put(c.score);
    w.put(static_cast<uint8_t>(c.active));
  }
  w.put(kEndMarker);
  if (!out) throw std::runtime_error(path + ": write failed");
}

std::unique_ptr<GlobalSlam> GlobalSlam::load(const std::string& path, const GlobalSlamConfig& config) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::string header;
  std::getline(in, header);
  std::istringstream hs(header);
  std::string magic;
  int version = -1;
  hs >> magic >> version;
  if (magic != kMagic) throw std::runtime_error(path + ": not a pose graph file (first line '" + header.substr(0, 40) + "')");
  if (version != kFileVersion) {
    throw std::runtime_error(path + ": pose graph version " + std::to_string(version) + ", this build reads version " +
                             std::to_string(kFileVersion));
  }
  Reader r(in, path);
  auto slam = std::make_unique<GlobalSlam>(config);
  const std::size_t submaps = r.count("the submap count");
  for (std::size_t i = 0; i < submaps; ++i) {
    const int32_t id = r.get<int32_t>("a submap's id");
    if (id != static_cast<int32_t>(i)) r.fail("submap " + std::to_string(i) + " has id " + std::to_string(id));
    const Pose2D local = r.pose("a submap's local pose");
    const Pose2D global = r.pose("a submap's global pose");
    const int32_t scans = r.get<int32_t>("a submap's scan count");
    SubmapEntry e;
    e.first_travel = r.get<double>("a submap's travel");
    e.last_travel = r.get<double>("a submap's travel");
    e.tie_travel = r.vec<double>("a submap's ties");
    const uint32_t levels = r.get<uint32_t>("a submap's level count");
    if (levels < 1 || levels > 8) r.fail("submap " + std::to_string(i) + " has " + std::to_string(levels) + " levels");
    std::vector<LogOddsGrid> grids;
    for (uint32_t l = 0; l < levels; ++l) grids.push_back(read_grid(r));
    e.submap = std::make_shared<const Submap>(id, local, std::move(grids), scans);
    e.searchable = config.loop_closure;
    slam->graph_.add_submap(global);
    slam->submaps_.push_back(std::move(e));
  }
  const std::size_t nodes = r.count("the node count");
  for (std::size_t i = 0; i < nodes; ++i) {
    Node n;
    n.local_pose = r.pose("a node's local pose");
    const Pose2D global = r.pose("a node's global pose");
    n.travel = r.get<double>("a node's travel");
    for (int32_t s : r.vec<int32_t>("a node's submaps")) {
      if (s < 0 || static_cast<std::size_t>(s) >= submaps) r.fail("node " + std::to_string(i) + " names submap " + std::to_string(s));
      n.submaps.push_back(s);
    }
    n.points = r.vec<Eigen::Vector2d>("a node's points");
    slam->graph_.add_node(global);
    slam->nodes_.push_back(std::move(n));
  }
  const std::size_t constraints = r.count("the constraint count");
  for (std::size_t i = 0; i < constraints; ++i) {
    PoseConstraint c;
    const uint8_t kind = r.get<uint8_t>("a constraint's kind");
    if (kind > static_cast<uint8_t>(PoseConstraint::Kind::kOdometry)) r.fail("constraint " + std::to_string(i) + " has kind " + std::to_string(kind));
    c.kind = static_cast<PoseConstraint::Kind>(kind);
    c.from = r.get<int32_t>("a constraint");
    c.to = r.get<int32_t>("a constraint");
    c.relative = r.pose("a constraint");
    c.translation_weight = r.get<double>("a constraint");
    c.rotation_weight = r.get<double>("a constraint");
    c.score = r.get<double>("a constraint");
    c.active = r.get<uint8_t>("a constraint") != 0;
    try {
      slam->graph_.add_constraint(c);
    } catch (const std::out_of_range&) {
      r.fail("constraint " + std::to_string(i) + " names a node or submap that is not in the file");
    }
    if (c.kind == PoseConstraint::Kind::kLoopClosure && c.active) ++slam->stats_.loop_closures;
  }
  if (r.get<uint32_t>("the end marker") != kEndMarker) r.fail("no end marker");
  return slam;
}

}  // namespace veer::slam
