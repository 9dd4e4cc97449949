// TransformBuffer: the frame tree, its validation, and lookups through common ancestors.
#include "veer_runtime/tf_buffer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "tf_buffer_time_cache.hpp"

namespace veer {
namespace {

using Kind = TransformError::Kind;

constexpr double kRotationTolerance = 1e-3;
constexpr double kMinimumQuaternionNorm = 1e-6;
constexpr size_t kMostFramesInMessages = 20;

std::string stripped(const std::string& frame) {
  return (!frame.empty() && frame.front() == '/') ? frame.substr(1) : frame;
}

std::string time_text(Time time) {
  const uint64_t magnitude = time.ns < 0 ? 0 - static_cast<uint64_t>(time.ns) : time.ns;
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%s%llu.%09llu", time.ns < 0 ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1000000000ULL),
                static_cast<unsigned long long>(magnitude % 1000000000ULL));
  return buffer;
}

std::string link_text(const std::string& parent, const std::string& child) {
  return "'" + parent + "' -> '" + child + "'";
}

}  // namespace

Eigen::Isometry3d make_transform(const Eigen::Vector3d& translation,
                                 const Eigen::Quaterniond& rotation) {
  if (!translation.allFinite() || !rotation.coeffs().allFinite()) {
    throw TransformError(Kind::InvalidArgument, "a transform has a NaN or infinite value");
  }
  if (rotation.norm() < kMinimumQuaternionNorm) {
    throw TransformError(Kind::InvalidArgument,
                         "the quaternion (" + std::to_string(rotation.x()) + ", " +
                             std::to_string(rotation.y()) + ", " + std::to_string(rotation.z()) +
                             ", " + std::to_string(rotation.w()) + ") cannot be normalized");
  }
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = rotation.normalized().toRotationMatrix();
  out.translation() = translation;
  return out;
}

TransformBuffer::TransformBuffer(Duration cache_time) : cache_time_(cache_time) {}

TransformBuffer::~TransformBuffer() = default;

const TransformBuffer::Link* TransformBuffer::link_of(const std::string& child) const {
  const auto it = links_.find(child);
  return it == links_.end() ? nullptr : &it->second;
}

bool TransformBuffer::set_transform(const StampedTransform& transform, const std::string& authority,
                                    bool is_static) {
  const std::string parent = stripped(transform.parent_frame);
  const std::string child = stripped(transform.child_frame);
  const std::string from = " (from '" + authority + "')";
  if (parent.empty() || child.empty()) {
    throw TransformError(Kind::InvalidArgument,
                         "a transform has an empty " +
                             std::string(child.empty() ? "child" : "parent") + " frame id" + from);
  }
  if (parent == child) {
    throw TransformError(Kind::InvalidArgument,
                         "frame '" + child + "' cannot be its own parent" + from);
  }
  if (!transform.transform.matrix().allFinite()) {
    throw TransformError(Kind::InvalidArgument, "transform " + link_text(parent, child) +
                                                    " has a NaN or infinite value" + from);
  }
  const Eigen::Matrix3d rotation = transform.transform.linear();
  const double off_unit =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off_unit > kRotationTolerance || rotation.determinant() < 0) {
    throw TransformError(Kind::InvalidArgument, "transform " + link_text(parent, child) +
                                                    " has a linear part that is not a rotation" +
                                                    from);
  }
  TransformSample sample;
  sample.stamp = transform.stamp;
  sample.translation = transform.transform.translation();
  sample.rotation = Eigen::Quaterniond(rotation).normalized();

  std::lock_guard<std::mutex> lock(mutex_);
  for (const Link* above = link_of(parent); above != nullptr; above = link_of(above->parent)) {
    if (above->parent == child) {
      throw TransformError(Kind::InvalidArgument, "transform " + link_text(parent, child) +
                                                      " would close a loop: '" + parent +
                                                      "' is below '" + child + "'" + from);
    }
  }
  Link& link = links_[child];
  if (!link.cache || link.parent != parent || link.cache->is_static() != is_static) {
    link.parent = parent;
    link.cache = std::make_unique<TransformTimeCache>(is_static, cache_time_);
  }
  link.authority = authority;
  frames_.insert(parent);
  frames_.insert(child);
  return link.cache->insert(sample);
}

void TransformBuffer::check_known(const std::string& frame) const {
  if (frames_.count(frame) > 0) return;
  std::string known;
  size_t listed = 0;
  for (const std::string& name : frames_) {
    if (listed++ == kMostFramesInMessages) {
      known += ", ...";
      break;
    }
    known += (known.empty() ? "" : ", ") + name;
  }
  throw TransformError(Kind::UnknownFrame, "frame '" + frame + "' does not exist (known: " +
                                               (known.empty() ? "none" : known) + ")");
}

std::vector<std::string> TransformBuffer::chain_to_root(const std::string& frame) const {
  std::vector<std::string> chain{frame};
  for (const Link* link = link_of(frame); link != nullptr && chain.size() <= links_.size();
       link = link_of(link->parent)) {
    chain.push_back(link->parent);
  }
  return chain;
}

StampedTransform TransformBuffer::lookup(const std::string& target_frame,
                                         const std::string& source_frame, Time time) const {
  const std::string target = stripped(target_frame);
  const std::string source = stripped(source_frame);
  if (target.empty() || source.empty()) {
    throw TransformError(Kind::InvalidArgument, "a lookup names an empty frame id");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  check_known(target);
  check_known(source);
  StampedTransform result;
  result.parent_frame = target;
  result.child_frame = source;
  result.stamp = time;
  if (target == source) return result;

  const std::vector<std::string> source_chain = chain_to_root(source);
  const std::vector<std::string> target_chain = chain_to_root(target);
  size_t source_depth = 0;
  auto target_it = target_chain.end();
  for (; source_depth < source_chain.size(); ++source_depth) {
    target_it = std::find(target_chain.begin(), target_chain.end(), source_chain[source_depth]);
    if (target_it != target_chain.end()) break;
  }
  if (target_it == target_chain.end()) {
    throw TransformError(Kind::NotConnected,
                         "'" + target + "' and '" + source +
                             "' are not connected: they are in two trees (rooted at '" +
                             target_chain.back() + "' and '" + source_chain.back() + "')");
  }
  const size_t target_depth = static_cast<size_t>(target_it - target_chain.begin());

  // The query time: the given one, or the newest time every dynamic link of the chain has.
  Time query = time;
  if (time.is_zero()) {
    bool first = true;
    const auto lower_to_newest = [&](const std::vector<std::string>& chain, size_t depth) {
      for (size_t i = 0; i < depth; ++i) {
        const TransformTimeCache& cache = *link_of(chain[i])->cache;
        if (cache.is_static()) continue;
        if (first || cache.newest() < query) query = cache.newest();
        first = false;
      }
    };
    lower_to_newest(source_chain, source_depth);
    lower_to_newest(target_chain, target_depth);
    result.stamp = query;
  }

  const auto ancestor_from = [&](const std::vector<std::string>& chain, size_t depth) {
    Eigen::Isometry3d ancestor_from_frame = Eigen::Isometry3d::Identity();
    for (size_t i = 0; i < depth; ++i) {
      const Link& link = *link_of(chain[i]);
      const std::optional<TransformSample> sample = link.cache->at(query);
      if (!sample) {
        const bool past = query < link.cache->oldest();
        throw TransformError(
            Kind::Extrapolation,
            std::string("extrapolation into the ") + (past ? "past" : "future") + ": " +
                (time.is_zero() ? "latest common time " : "requested time ") + time_text(query) +
                " but " + link_text(link.parent, chain[i]) + " has data from " +
                time_text(link.cache->oldest()) + " to " + time_text(link.cache->newest()) +
                " (looking up the transform from '" + source + "' to '" + target + "')");
      }
      ancestor_from_frame = sample->isometry() * ancestor_from_frame;
    }
    return ancestor_from_frame;
  };
  const Eigen::Isometry3d ancestor_from_source = ancestor_from(source_chain, source_depth);
  const Eigen::Isometry3d ancestor_from_target = ancestor_from(target_chain, target_depth);
  result.transform = ancestor_from_target.inverse() * ancestor_from_source;
  return result;
}

bool TransformBuffer::can_transform(const std::string& target_frame,
                                    const std::string& source_frame, Time time,
                                    std::string* error) const {
  try {
    lookup(target_frame, source_frame, time);
    return true;
  } catch (const TransformError& e) {
    if (error != nullptr) *error = e.what();
    return false;
  }
}

std::vector<std::string> TransformBuffer::frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {frames_.begin(), frames_.end()};
}

std::string TransformBuffer::frames_as_string() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string out;
  for (const auto& [child, link] : links_) {
    out += child + ": parent '" + link.parent + "', ";
    if (link.cache->is_static()) {
      out += "static";
    } else {
      out += std::to_string(link.cache->size()) + " samples from " +
             time_text(link.cache->oldest()) + " to " + time_text(link.cache->newest());
    }
    out += ", from '" + link.authority + "'\n";
  }
  return out;
}

void TransformBuffer::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  frames_.clear();
  for (auto it = links_.begin(); it != links_.end();) {
    if (!it->second.cache->is_static()) {
      it = links_.erase(it);
      continue;
    }
    frames_.insert(it->first);
    frames_.insert(it->second.parent);
    ++it;
  }
}

}  // namespace veer
