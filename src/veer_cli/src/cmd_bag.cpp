// veer bag record | info | play: recordings in rosbag2's MCAP layout. A bag is a folder with
// <name>_0.mcap and metadata.yaml, as rosbag2's mcap storage plugin writes them: profile "ros2",
// one schema per type (encoding ros2msg, the .msg text with its dependencies, as the Foxglove
// bridge sends it), one channel per topic (message encoding cdr, metadata offered_qos_profiles
// and topic_type_hash), messages in zstd-compressed chunks each followed by its message
// indexes, then the summary (schemas, channels, statistics, chunk indexes) and the footer.
// MCAP spec: https://mcap.dev/spec. No MCAP library is packaged by Debian, so the writer and
// reader are here (zstd for the chunks, zlib's crc32 for their checksums). The schemas are built
// from the .msg files installed with veer_interfaces.
//
// A chunk is written and flushed every half second (or MiB), so a recorder killed mid-way
// leaves a file that opens with every message up to its last complete chunk; the reader says
// where such a file stops. A corrupt chunk (bad checksum, bad compression, a record running
// past its end) is an error naming the file and the offset.
#include <yaml-cpp/yaml.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <veer_interfaces/type_registry.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "veer_runtime/error.hpp"
#include "veer_runtime/graph.hpp"
#include "veer_runtime/names.hpp"
#include "veer_runtime/timer.hpp"

namespace veer::cli {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = "\x89MCAP0\r\n";
constexpr std::size_t kMagicSize = 8;
enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// ------------------------------------------------------------------ bytes
struct Bytes {
  std::string b;
  void u8(uint8_t v) { b.push_back(static_cast<char>(v)); }
  void u16(uint16_t v) {
    for (int i = 0; i < 2; ++i) u8(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<uint8_t>(v >> (8 * i)));
  }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    b += s;
  }
  void bytes32(const std::string& s) { str(s); }
  void string_map(const std::map<std::string, std::string>& m) {
    Bytes e;
    for (const auto& [k, v] : m) {
      e.str(k);
      e.str(v);
    }
    str(e.b);
  }
};

std::string record(uint8_t op, const std::string& body) {
  Bytes r;
  r.u8(op);
  r.u64(body.size());
  return r.b + body;
}

// Reads little-endian fields of one record's body; running past its end throws, naming
// `where` (the file and the record's offset).
class Cursor {
 public:
  Cursor(const char* data, std::size_t size, std::string where)
      : p_(data), end_(data + size), where_(std::move(where)) {}
  uint64_t uint(int bytes) {
    need(static_cast<std::size_t>(bytes));
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i)
      v |= static_cast<uint64_t>(static_cast<uint8_t>(p_[i])) << (8 * i);
    p_ += bytes;
    return v;
  }
  std::string str() {
    const auto n = static_cast<std::size_t>(uint(4));
    need(n);
    std::string s(p_, n);
    p_ += n;
    return s;
  }
  std::map<std::string, std::string> string_map() {
    const std::string body = str();
    Cursor c(body.data(), body.size(), where_);
    std::map<std::string, std::string> m;
    while (!c.done()) {
      std::string k = c.str();
      m[k] = c.str();
    }
    return m;
  }
  std::string rest() {
    std::string s(p_, static_cast<std::size_t>(end_ - p_));
    p_ = end_;
    return s;
  }
  bool done() const { return p_ >= end_; }

 private:
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end_ - p_) < n)
      throw Error(where_ + ": a field runs past the record's end");
  }
  const char* p_;
  const char* end_;
  std::string where_;
};

uint32_t crc_of(const std::string& s) {
  return static_cast<uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(s.data()), static_cast<uInt>(s.size())));
}

// ------------------------------------------------------------------ writer
class McapWriter {
 public:
  explicit McapWriter(const std::string& path)
      : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw Error("cannot write '" + path + "'");
    Bytes h;
    h.str("ros2");
    h.str("veer");
    put(std::string(kMagic, kMagicSize) + record(kHeader, h.b));
    out_.flush();
  }
  ~McapWriter() {
    if (!closed_) close();
  }

  uint16_t add_schema(const std::string& name, const std::string& text) {
    const uint16_t id = static_cast<uint16_t>(schemas_.size() + 1);
    Bytes s;
    s.u16(id);
    s.str(name);
    s.str("ros2msg");
    s.bytes32(text);
    schemas_.push_back(record(kSchema, s.b));
    put(schemas_.back());
    return id;
  }

  uint16_t add_channel(const std::string& topic, uint16_t schema_id,
                       const std::map<std::string, std::string>& metadata) {
    const uint16_t id = static_cast<uint16_t>(channels_.size() + 1);
    Bytes c;
    c.u16(id);
    c.u16(schema_id);
    c.str(topic);
    c.str("cdr");
    c.string_map(metadata);
    channels_.push_back(record(kChannel, c.b));
    put(channels_.back());
    counts_[id] = 0;
    return id;
  }

  void write(uint16_t channel, uint64_t log_time, uint64_t publish_time, const uint8_t* data,
             std::size_t size) {
    Bytes m;
    m.u16(channel);
    m.u32(counts_[channel]);
    m.u64(log_time);
    m.u64(publish_time);
    m.b.append(reinterpret_cast<const char*>(data), size);
    if (chunk_.empty()) {
      chunk_start_ = log_time;
      chunk_opened_ = std::chrono::steady_clock::now();
    }
    chunk_start_ = std::min(chunk_start_, log_time);
    chunk_end_ = std::max(chunk_end_, log_time);
    index_[channel].emplace_back(log_time, chunk_.size());
    chunk_ += record(kMessage, m.b);
    ++counts_[channel];
    ++message_count_;
    start_ = std::min(start_, log_time);
    end_ = std::max(end_, log_time);
  }

  // Writes the open chunk if it is this old or this big.
  void flush_if(std::chrono::milliseconds age, std::size_t bytes) {
    if (!chunk_.empty() &&
        (chunk_.size() >= bytes || std::chrono::steady_clock::now() - chunk_opened_ >= age)) {
      flush_chunk();
    }
  }

  void flush_chunk() {
    if (chunk_.empty()) return;
    std::string compressed(ZSTD_compressBound(chunk_.size()), '\0');
    const std::size_t n =
        ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), 3);
    if (ZSTD_isError(n)) throw Error("zstd: " + std::string(ZSTD_getErrorName(n)));
    compressed.resize(n);
    Bytes c;
    c.u64(chunk_start_);
    c.u64(chunk_end_);
    c.u64(chunk_.size());
    c.u32(crc_of(chunk_));
    c.str("zstd");
    c.u64(compressed.size());
    c.b += compressed;
    const uint64_t chunk_offset = offset_;
    const std::string chunk_record = record(kChunk, c.b);
    put(chunk_record);
    std::map<uint16_t, uint64_t> index_offsets;
    const uint64_t indexes_start = offset_;
    for (const auto& [channel, entries] : index_) {
      Bytes i;
      i.u16(channel);
      Bytes list;
      for (const auto& [t, o] : entries) {
        list.u64(t);
        list.u64(o);
      }
      i.str(list.b);
      index_offsets[channel] = offset_;
      put(record(kMessageIndex, i.b));
    }
    Bytes ci;
    ci.u64(chunk_start_);
    ci.u64(chunk_end_);
    ci.u64(chunk_offset);
    ci.u64(chunk_record.size());
    Bytes offsets;
    for (const auto& [channel, o] : index_offsets) {
      offsets.u16(channel);
      offsets.u64(o);
    }
    ci.str(offsets.b);
    ci.u64(offset_ - indexes_start);
    ci.str("zstd");
    ci.u64(compressed.size());
    ci.u64(chunk_.size());
    chunk_indexes_.push_back(record(kChunkIndex, ci.b));
    chunk_.clear();
    index_.clear();
    chunk_end_ = 0;
    out_.flush();
  }

  void close() {
    flush_chunk();
    Bytes de;
    de.u32(0);
    put(record(kDataEnd, de.b));
    const uint64_t summary_start = offset_;
    std::vector<std::pair<uint8_t, std::pair<uint64_t, uint64_t>>> groups;
    auto group = [&](uint8_t op, const std::vector<std::string>& records) {
      if (records.empty()) return;
      const uint64_t start = offset_;
      for (const auto& r : records) put(r);
      groups.push_back({op, {start, offset_ - start}});
    };
    group(kSchema, schemas_);
    group(kChannel, channels_);
    Bytes st;
    st.u64(message_count_);
    st.u16(static_cast<uint16_t>(schemas_.size()));
    st.u32(static_cast<uint32_t>(channels_.size()));
    st.u32(0);
    st.u32(0);
    st.u32(static_cast<uint32_t>(chunk_indexes_.size()));
    st.u64(message_count_ ? start_ : 0);
    st.u64(end_);
    Bytes counts;
    for (const auto& [c, n] : counts_) {
      counts.u16(c);
      counts.u64(n);
    }
    st.str(counts.b);
    group(kStatistics, {record(kStatistics, st.b)});
    group(kChunkIndex, chunk_indexes_);
    const uint64_t summary_offset_start = offset_;
    for (const auto& [op, range] : groups) {
      Bytes so;
      so.u8(op);
      so.u64(range.first);
      so.u64(range.second);
      put(record(kSummaryOffset, so.b));
    }
    Bytes f;
    f.u64(summary_start);
    f.u64(summary_offset_start);
    f.u32(0);
    put(record(kFooter, f.b) + std::string(kMagic, kMagicSize));
    out_.flush();
    if (!out_) throw Error("writing '" + path_ + "' failed");
    closed_ = true;
  }

  uint64_t message_count() const { return message_count_; }
  uint64_t count(uint16_t channel) const { return counts_.at(channel); }
  uint64_t start() const { return message_count_ ? start_ : 0; }
  uint64_t end() const { return end_; }

 private:
  void put(const std::string& s) {
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
    offset_ += s.size();
  }

  std::string path_;
  std::ofstream out_;
  uint64_t offset_{0};
  std::vector<std::string> schemas_, channels_, chunk_indexes_;
  std::map<uint16_t, uint32_t> counts_;
  std::string chunk_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> index_;
  uint64_t chunk_start_{0}, chunk_end_{0};
  std::chrono::steady_clock::time_point chunk_opened_{};
  uint64_t message_count_{0};
  uint64_t start_{UINT64_MAX}, end_{0};
  bool closed_{false};
};

// ------------------------------------------------------------------ reader
struct BagChannel {
  std::string topic, type, schema;
  std::map<std::string, std::string> metadata;
  uint64_t count{0};
};
struct BagMessage {
  uint16_t channel;
  uint64_t log_time, publish_time;
  std::string data;
};
struct Bag {
  std::string file;
  uint64_t size{0};
  std::map<uint16_t, BagChannel> channels;
  std::vector<BagMessage> messages;
  // Where a file that did not end (no footer) stops: "truncated at offset N (...)"; else "".
  std::string incomplete;
};

void read_records(Bag& bag, const char* data, std::size_t size, uint64_t base, bool in_chunk,
                  std::map<uint16_t, std::string>& schema_names,
                  std::map<uint16_t, std::string>& schema_texts, bool& ended);

// Reads one MCAP file: every message of the data section, chunks decompressed and checked.
Bag read_mcap(const std::string& path) {
  Bag bag;
  bag.file = path;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "'");
  std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bag.size = file.size();
  if (file.size() < kMagicSize || file.compare(0, kMagicSize, kMagic, kMagicSize) != 0) {
    throw Error(path + ": offset 0: not an MCAP file (no MCAP magic)");
  }
  std::map<uint16_t, std::string> schema_names, schema_texts;
  bool ended = false;
  read_records(bag, file.data() + kMagicSize, file.size() - kMagicSize, kMagicSize, false,
               schema_names, schema_texts, ended);
  return bag;
}

void read_records(Bag& bag, const char* data, std::size_t size, uint64_t base, bool in_chunk,
                  std::map<uint16_t, std::string>& schema_names,
                  std::map<uint16_t, std::string>& schema_texts, bool& ended) {
  std::size_t pos = 0;
  while (pos < size && !ended) {
    const uint64_t offset = base + pos;
    const std::string where =
        bag.file + ": offset " + std::to_string(offset) + (in_chunk ? " (in a chunk)" : "");
    if (size - pos < 9) {
      if (in_chunk) throw Error(where + ": a record header runs past the chunk's end");
      bag.incomplete =
          "truncated at offset " + std::to_string(offset) + " (a record header cut short)";
      return;
    }
    Cursor header(data + pos, 9, where);
    const auto op = static_cast<uint8_t>(header.uint(1));
    const uint64_t length = header.uint(8);
    if (length > size - pos - 9) {
      if (in_chunk)
        throw Error(where + ": a record of " + std::to_string(length) +
                    " bytes runs past the chunk's end");
      bag.incomplete = "truncated at offset " + std::to_string(offset) + " (a record of " +
                       std::to_string(length) + " bytes, " + std::to_string(size - pos - 9) +
                       " left)";
      return;
    }
    Cursor c(data + pos + 9, static_cast<std::size_t>(length), where);
    switch (op) {
      case kSchema: {
        const auto id = static_cast<uint16_t>(c.uint(2));
        schema_names[id] = c.str();
        const std::string encoding = c.str();
        schema_texts[id] = c.str();
        break;
      }
      case kChannel: {
        const auto id = static_cast<uint16_t>(c.uint(2));
        const auto schema = static_cast<uint16_t>(c.uint(2));
        BagChannel ch;
        ch.topic = c.str();
        const std::string encoding = c.str();
        if (encoding != "cdr")
          throw Error(where + ": channel '" + ch.topic + "' has message encoding '" + encoding +
                      "', not cdr");
        ch.metadata = c.string_map();
        if (schema_names.count(schema) == 0)
          throw Error(where + ": channel '" + ch.topic + "' names an unknown schema " +
                      std::to_string(schema));
        ch.type = schema_names[schema];
        ch.schema = schema_texts[schema];
        const uint64_t count = bag.channels.count(id) ? bag.channels[id].count : 0;
        bag.channels[id] = ch;
        bag.channels[id].count = count;
        break;
      }
      case kMessage: {
        BagMessage m;
        m.channel = static_cast<uint16_t>(c.uint(2));
        c.uint(4);
        m.log_time = c.uint(8);
        m.publish_time = c.uint(8);
        m.data = c.rest();
        auto ch = bag.channels.find(m.channel);
        if (ch == bag.channels.end())
          throw Error(where + ": a message on unknown channel " + std::to_string(m.channel));
        ++ch->second.count;
        bag.messages.push_back(std::move(m));
        break;
      }
      case kChunk: {
        c.uint(8);
        c.uint(8);
        const uint64_t uncompressed_size = c.uint(8);
        const auto crc = static_cast<uint32_t>(c.uint(4));
        const std::string compression = c.str();
        const uint64_t compressed_size = c.uint(8);
        const std::string compressed = c.rest();
        if (compressed.size() != compressed_size)
          throw Error(where + ": a chunk's records do not fill it");
        std::string records;
        if (compression.empty()) {
          records = compressed;
        } else if (compression == "zstd") {
          records.resize(static_cast<std::size_t>(uncompressed_size));
          const std::size_t n =
              ZSTD_decompress(records.data(), records.size(), compressed.data(), compressed.size());
          if (ZSTD_isError(n) || n != uncompressed_size) {
            throw Error(where + ": a zstd chunk does not decompress to its " +
                        std::to_string(uncompressed_size) + " bytes" +
                        (ZSTD_isError(n) ? std::string(" (") + ZSTD_getErrorName(n) + ")" : ""));
          }
        } else {
          throw Error(where + ": chunk compression '" + compression +
                      "' is not supported (zstd or none)");
        }
        if (crc != 0 && crc_of(records) != crc)
          throw Error(where + ": a chunk's CRC does not match its records (corrupt)");
        read_records(bag, records.data(), records.size(), offset, true, schema_names, schema_texts,
                     ended);
        break;
      }
      case kDataEnd:
      case kFooter:
        ended = true;
        break;
      default:  // header, indexes, attachments, metadata: nothing the messages need
        break;
    }
    pos += 9 + static_cast<std::size_t>(length);
  }
  if (!in_chunk && !ended && bag.incomplete.empty()) {
    bag.incomplete = "truncated at offset " + std::to_string(base + pos) +
                     " (the file ends before its data end record)";
  }
}

// The .mcap file of a bag folder (or the file itself).
std::string mcap_of(const std::string& dir) {
  if (fs::is_regular_file(dir)) return dir;
  if (!fs::is_directory(dir)) throw Error("bag '" + dir + "' does not exist");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".mcap") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error("bag '" + dir + "' holds no .mcap file");
  return files.front();
}

Bag open_bag(const std::string& dir) {
  Bag bag = read_mcap(mcap_of(dir));
  if (!bag.incomplete.empty()) {
    std::cerr << "veer: warning: " << bag.file << ": " << bag.incomplete
              << "; the messages up to its last complete chunk are read\n";
  }
  std::stable_sort(
      bag.messages.begin(), bag.messages.end(),
      [](const BagMessage& a, const BagMessage& b) { return a.log_time < b.log_time; });
  return bag;
}

// ------------------------------------------------------------------ metadata.yaml
std::string qos_yaml(const QoS& q) {
  std::ostringstream s;
  s << "- history: " << (q.history == History::KeepAll ? 2 : 1) << "\n  depth: " << q.depth
    << "\n  reliability: " << (q.reliability == Reliability::Reliable ? 1 : 2)
    << "\n  durability: " << (q.durability == Durability::TransientLocal ? 1 : 2)
    << "\n  deadline:\n    sec: 9223372036\n    nsec: 854775807\n  lifespan:\n    sec: 9223372036\n"
       "    nsec: 854775807\n  liveliness: 1\n  liveliness_lease_duration:\n    sec: 9223372036\n"
       "    nsec: 854775807\n  avoid_ros_namespace_conventions: false";
  return s.str();
}

void write_metadata(const std::string& dir, const std::string& file, const McapWriter& w,
                    const std::map<uint16_t, BagChannel>& channels) {
  YAML::Emitter e;
  const auto ns = [](uint64_t v) { return static_cast<unsigned long long>(v); };
  e << YAML::BeginMap << YAML::Key << "rosbag2_bagfile_information" << YAML::Value
    << YAML::BeginMap;
  e << YAML::Key << "version" << YAML::Value << 9;
  e << YAML::Key << "storage_identifier" << YAML::Value << "mcap";
  const uint64_t duration = w.end() > w.start() ? w.end() - w.start() : 0;
  e << YAML::Key << "duration" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds"
    << YAML::Value << ns(duration) << YAML::EndMap;
  e << YAML::Key << "starting_time" << YAML::Value << YAML::BeginMap << YAML::Key
    << "nanoseconds_since_epoch" << YAML::Value << ns(w.start()) << YAML::EndMap;
  e << YAML::Key << "message_count" << YAML::Value << ns(w.message_count());
  e << YAML::Key << "topics_with_message_count" << YAML::Value << YAML::BeginSeq;
  for (const auto& [id, c] : channels) {
    e << YAML::BeginMap << YAML::Key << "topic_metadata" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "name" << YAML::Value << c.topic << YAML::Key << "type" << YAML::Value
      << c.type;
    e << YAML::Key << "serialization_format" << YAML::Value << "cdr";
    e << YAML::Key << "offered_qos_profiles" << YAML::Value
      << c.metadata.at("offered_qos_profiles");
    e << YAML::Key << "type_description_hash" << YAML::Value << c.metadata.at("topic_type_hash");
    e << YAML::EndMap << YAML::Key << "message_count" << YAML::Value << ns(w.count(id))
      << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "compression_format" << YAML::Value << "" << YAML::Key << "compression_mode"
    << YAML::Value << "";
  e << YAML::Key << "relative_file_paths" << YAML::Value << YAML::BeginSeq << file << YAML::EndSeq;
  e << YAML::Key << "files" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  e << YAML::Key << "path" << YAML::Value << file;
  e << YAML::Key << "starting_time" << YAML::Value << YAML::BeginMap << YAML::Key
    << "nanoseconds_since_epoch" << YAML::Value << ns(w.start()) << YAML::EndMap;
  e << YAML::Key << "duration" << YAML::Value << YAML::BeginMap << YAML::Key << "nanoseconds"
    << YAML::Value << ns(duration) << YAML::EndMap;
  e << YAML::Key << "message_count" << YAML::Value << ns(w.message_count()) << YAML::EndMap
    << YAML::EndSeq;
  e << YAML::Key << "custom_data" << YAML::Value << YAML::Null;
  e << YAML::Key << "ros_distro" << YAML::Value << "jazzy";
  e << YAML::EndMap << YAML::EndMap;
  std::ofstream out(fs::path(dir) / "metadata.yaml");
  out << e.c_str() << "\n";
  if (!out) throw Error("cannot write '" + (fs::path(dir) / "metadata.yaml").string() + "'");
}

// ------------------------------------------------------------------ schemas
// The ros2msg schema of `ros_type` as rosbag2 writes it: the type's .msg text, then each type it
// uses (once, in the order first met) after a line of 80 '=' and "MSG: pkg/Name".
std::string ros2msg_schema(const std::string& ros_type) {
  static const fs::path share = find_package_share("veer_interfaces");
  const auto text_of = [](std::string_view name) {
    const auto first = name.find('/');
    const auto last = name.rfind('/');
    const fs::path file = share / std::string(name.substr(0, first)) / "msg" /
                          (std::string(name.substr(last + 1)) + ".msg");
    std::ifstream in(file);
    if (!in)
      throw Error("no .msg definition of '" + std::string(name) + "' (" + file.string() + ")");
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const auto* root = introspection::find_type(ros_type);
  if (root == nullptr) throw Error("unknown message type '" + ros_type + "'");
  std::string schema = text_of(root->ros_name);
  std::set<std::string_view> seen{root->ros_name};
  std::function<void(const introspection::TypeDescription&)> add = [&](const auto& type) {
    for (const auto& f : type.fields) {
      if (f.kind != introspection::FieldKind::Nested || !seen.insert(f.nested_type).second)
        continue;
      const auto* nested = introspection::find_type(f.nested_type);
      if (nested == nullptr)
        throw Error("unknown message type '" + std::string(f.nested_type) + "'");
      const std::string_view n = nested->ros_name;
      if (!schema.empty() && schema.back() != '\n') schema += '\n';
      schema += std::string(80, '=') + "\nMSG: " + std::string(n.substr(0, n.find('/'))) +
                std::string(n.substr(n.rfind('/'))) + "\n" + text_of(n);
      add(*nested);
    }
  };
  add(*root);
  return schema;
}

// ------------------------------------------------------------------ record
struct RecordOptions {
  std::string out;
  std::vector<std::string> topics;
  bool all{false};
};

int bag_record(const RecordOptions& o) {
  if (o.out.empty()) throw Error("veer bag record needs -o DIR");
  if (o.topics.empty() && !o.all) throw Error("name the topics to record, or -a for all");
  if (fs::exists(o.out)) throw Error("bag folder '" + o.out + "' exists already");
  fs::create_directories(o.out);
  const std::string file = fs::path(o.out).filename().string() + "_0.mcap";
  McapWriter writer((fs::path(o.out) / file).string());
  std::set<std::string> wanted;
  for (const auto& t : o.topics) wanted.insert(names::expand(t, "_veer_cli", "/"));
  auto s = CliSession::create();
  std::mutex mutex;  // the writer: callbacks and the timer run on the executor, stop on main
  std::map<std::string, uint16_t> schema_ids;
  std::map<uint16_t, BagChannel> channels;
  std::map<std::pair<std::string, std::string>, std::shared_ptr<GenericSubscription>> subs;
  auto refresh = [&] {
    std::map<std::pair<std::string, std::string>, std::vector<QoS>> writers;
    for (const auto& e : s.context->graph().endpoints()) {
      if (!e.is_writer) continue;
      const std::string topic = names::dds_to_topic(e.dds_topic);
      if (topic.empty() || (!o.all && wanted.count(topic) == 0)) continue;
      writers[{topic, names::dds_to_ros_type(e.dds_type)}].push_back(e.qos);
    }
    for (const auto& [key, qos] : writers) {
      if (subs.count(key) != 0) continue;
      const auto* type = introspection::find_type(key.second);
      std::string schema;
      try {
        if (type != nullptr) schema = ros2msg_schema(key.second);
      } catch (const Error& e) {
        std::cerr << "veer: warning: " << e.what() << "\n";
        type = nullptr;
      }
      if (type == nullptr) {
        subs[key] = nullptr;
        std::cerr << "veer: warning: topic '" << key.first << "' of unknown type '" << key.second
                  << "' is not recorded\n";
        continue;
      }
      QoS q = qos::default_profile();
      bool reliable = true, transient = true;
      for (const auto& w : qos) {
        reliable = reliable && w.reliability == Reliability::Reliable;
        transient = transient && w.durability == Durability::TransientLocal;
      }
      if (!reliable) q.best_effort();
      if (transient) q.transient_local();
      q.keep_last(100);
      uint16_t channel = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        auto sid = schema_ids.find(key.second);
        if (sid == schema_ids.end())
          sid = schema_ids.emplace(key.second, writer.add_schema(key.second, schema)).first;
        BagChannel c;
        c.topic = key.first;
        c.type = key.second;
        c.metadata = {{"offered_qos_profiles", qos_yaml(qos.front())},
                      {"topic_type_hash", std::string(type->type_hash)}};
        channel = writer.add_channel(key.first, sid->second, c.metadata);
        channels[channel] = c;
      }
      subs[key] = s.node->create_generic_subscription(
          key.first, key.second, q,
          [&, channel](const std::vector<uint8_t>& cdr, const MessageInfo& info) {
            std::lock_guard<std::mutex> lock(mutex);
            const auto now = static_cast<uint64_t>(Clock::system_now().ns);
            writer.write(
                channel, now,
                static_cast<uint64_t>(info.source_timestamp.ns ? info.source_timestamp.ns
                                                               : static_cast<int64_t>(now)),
                cdr.data(), cdr.size());
            writer.flush_if(std::chrono::milliseconds(500), 1u << 20);
          });
      std::cout << "Subscribed to '" << key.first << "' (" << key.second << ")" << std::endl;
    }
  };
  auto graph_timer = s.node->create_wall_timer(Duration::from_seconds(0.2), refresh);
  auto flush_timer = s.node->create_wall_timer(Duration::from_seconds(0.1), [&] {
    std::lock_guard<std::mutex> lock(mutex);
    writer.flush_if(std::chrono::milliseconds(500), 1u << 20);
  });
  Executor::install_signal_handlers();
  std::cout << "Recording to '" << o.out << "' (Ctrl-C stops)" << std::endl;
  s.context->executor().spin_until([] { return Executor::interrupted(); },
                                   std::chrono::hours(24 * 365));
  graph_timer.reset();
  flush_timer.reset();
  subs.clear();
  std::lock_guard<std::mutex> lock(mutex);
  writer.close();
  write_metadata(o.out, file, writer, channels);
  std::cout << "Recorded " << writer.message_count() << " messages to '" << o.out << "'"
            << std::endl;
  return 0;
}

// ------------------------------------------------------------------ info
int bag_info(const std::string& dir) {
  const Bag bag = open_bag(dir);
  const uint64_t start = bag.messages.empty() ? 0 : bag.messages.front().log_time;
  const uint64_t end = bag.messages.empty() ? 0 : bag.messages.back().log_time;
  std::cout << "Files:             " << bag.file << "\n"
            << "Bag size:          " << bag.size << " B\n"
            << "Storage id:        mcap\n"
            << "Duration:          " << (end - start) / 1000000000 << "." << std::setfill('0')
            << std::setw(9) << (end - start) % 1000000000 << "s\n"
            << std::setfill(' ') << "Start:             " << start << " (ns since epoch)\n"
            << "End:               " << end << " (ns since epoch)\n"
            << "Messages:          " << bag.messages.size() << "\n"
            << "Topic information:";
  bool first = true;
  for (const auto& [id, c] : bag.channels) {
    std::cout << (first ? " " : "                   ") << "Topic: " << c.topic
              << " | Type: " << c.type << " | Count: " << c.count
              << " | Serialization Format: cdr\n";
    first = false;
  }
  if (first) std::cout << "\n";
  if (!bag.incomplete.empty()) std::cout << "Incomplete:        " << bag.incomplete << "\n";
  return 0;
}

// ------------------------------------------------------------------ play
int bag_play(const std::string& dir, double rate, bool loop, double delay_s) {
  if (!(rate > 0) || !std::isfinite(rate)) throw Error("--rate must be a positive number");
  const Bag bag = open_bag(dir);
  auto s = CliSession::create();
  std::map<uint16_t, std::shared_ptr<GenericPublisher>> pubs;
  for (const auto& [id, c] : bag.channels) {
    if (introspection::find_type(c.type) == nullptr) {
      std::cerr << "veer: warning: topic '" << c.topic << "' of unknown type '" << c.type
                << "' is not played\n";
      continue;
    }
    QoS q = qos::default_profile();
    const auto profiles = c.metadata.find("offered_qos_profiles");
    if (profiles != c.metadata.end()) {
      if (profiles->second.find("reliability: 2") != std::string::npos) q.best_effort();
      if (profiles->second.find("durability: 1") != std::string::npos) q.transient_local();
    }
    pubs[id] = s.node->create_generic_publisher(c.topic, c.type, q);
  }
  Executor::install_signal_handlers();
  std::cout << "Playing " << bag.messages.size() << " messages from '" << bag.file << "'"
            << (loop ? " in a loop" : "") << " (Ctrl-C stops)" << std::endl;
  // Time for subscribers to match the new publishers, as ros2 bag play --delay.
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  std::size_t played = 0;
  do {
    if (bag.messages.empty()) break;
    const auto wall0 = std::chrono::steady_clock::now();
    const uint64_t t0 = bag.messages.front().log_time;
    for (const auto& m : bag.messages) {
      if (Executor::interrupted()) break;
      const auto due = wall0 + std::chrono::nanoseconds(static_cast<int64_t>(
                                   static_cast<double>(m.log_time - t0) / rate));
      while (std::chrono::steady_clock::now() < due && !Executor::interrupted()) {
        std::this_thread::sleep_until(
            std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
      }
      auto p = pubs.find(m.channel);
      if (p == pubs.end()) continue;
      p->second->publish(std::vector<uint8_t>(m.data.begin(), m.data.end()));
      ++played;
    }
  } while (loop && !Executor::interrupted());
  for (auto& [id, p] : pubs) p->wait_for_acknowledgments(std::chrono::seconds(2));
  std::cout << "Played " << played << " messages from '" << bag.file << "'" << std::endl;
  return 0;
}

}  // namespace

void add_bag_commands(CLI::App& root, int& rc) {
  auto* bag =
      root.add_subcommand("bag", "Record, inspect and play recordings (rosbag2's MCAP layout).");
  bag->require_subcommand(1);
  static RecordOptions ro;
  auto* record_cmd =
      bag->add_subcommand("record", "Record topics into a new bag folder until Ctrl-C.");
  record_cmd->add_option("-o,--output", ro.out, "The bag folder to create.")->required();
  record_cmd->add_option("topics", ro.topics, "Topics to record.");
  record_cmd->add_flag("-a,--all", ro.all, "Record every topic, also those that appear later.");
  record_cmd->callback([&] { rc = bag_record(ro); });
  static std::string dir;
  auto* info = bag->add_subcommand("info", "Print a bag's topics, counts and times.");
  info->add_option("bag", dir, "The bag folder (or its .mcap file).")->required();
  info->callback([&] { rc = bag_info(dir); });
  static double rate = 1.0, delay = 1.0;
  static bool loop = false;
  auto* play = bag->add_subcommand("play", "Publish a bag's messages with their original timing.");
  play->add_option("bag", dir, "The bag folder (or its .mcap file).")->required();
  play->add_option("--rate,-r", rate, "Speed factor.")->capture_default_str();
  play->add_flag("--loop,-l", loop, "Start again at the end.");
  play->add_option("--delay,-d", delay, "Seconds to wait for subscribers before playing.")
      ->capture_default_str();
  play->callback([&] { rc = bag_play(dir, rate, loop, delay); });
}

}  // namespace veer::cli
