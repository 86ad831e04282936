#include "fsi/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace evtol::fsi {
namespace {

constexpr char kMagic[8] = {'E', 'V', 'T', 'O', 'L', 'C', 'K', 'P'};
// 3: a header and versioned sections; 2: one fixed layout with a 64-bit fingerprint of a
// hand-kept list of settings.
constexpr std::uint32_t kFormat = 3;

// The sections, each with the version this build writes and reads (docs/checkpoints.md): a
// change of a section's layout bumps its version here, and nowhere else.
struct SectionId {
  std::string_view tag;  // four characters
  std::uint32_t version;
};
constexpr SectionId kCaseKeys{"CASE", 1};  // the case's keys: count, then (name, value) texts
constexpr SectionId kDerived{"DERI", 1};   // the derived inputs, likewise
constexpr SectionId kRecords{"RECS", 2};   // count, bytes per record, then put_record's fields (2: hlle_faces)
constexpr SectionId kFlow{"FLOW", 1};      // variables per cell, cells, the doubles (cell by cell)
constexpr SectionId kSections[] = {kCaseKeys, kDerived, kRecords, kFlow};

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void put_vector(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) put(v[i]);
  }
  void put_text(std::string_view s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  // A section's header, its size patched in by end_section.
  std::size_t begin_section(const SectionId& id) {
    bytes.insert(bytes.end(), id.tag.begin(), id.tag.end());
    put(id.version);
    put(std::uint64_t{0});
    return bytes.size();
  }
  void end_section(std::size_t begin) {
    const auto size = static_cast<std::uint64_t>(bytes.size() - begin);
    std::memcpy(bytes.data() + begin - sizeof size, &size, sizeof size);
  }
  std::vector<char> bytes;
};

class Reader {
 public:
  Reader(const std::vector<char>& b, std::size_t begin, std::size_t end, std::string what)
      : bytes(b), at(begin), end(end), what(std::move(what)) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  Eigen::Vector3d get_vector() {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = get<double>();
    return v;
  }
  std::string get_text() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(bytes.data() + at, n);
    at += n;
    return s;
  }
  void need(std::size_t n) const {
    if (n > end - at) throw std::out_of_range(fmt::format("{} ends early", what));
  }
  const std::vector<char>& bytes;
  std::size_t at, end;
  std::string what;
};

void put_record(Writer& w, const FlowStepRecord& r) {
  w.put_vector(r.applied.force_world_N);
  w.put_vector(r.applied.torque_body_Nm);
  w.put_vector(r.loads.force_world_N);
  w.put_vector(r.loads.torque_body_Nm);
  w.put(r.footprint_m);
  w.put(r.max_ground_wind_mps);
  w.put(static_cast<std::int32_t>(r.inner_iterations));
  w.put(static_cast<std::int32_t>(r.residual_evaluations));
  w.put(r.first_residual);
  w.put(r.final_residual);
  w.put(static_cast<std::int32_t>(r.inner_stop));
  w.put(static_cast<std::int32_t>(r.sub_iterations));
  w.put(r.load_change);
  w.put(static_cast<std::int32_t>(r.hlle_faces));
}

FlowStepRecord get_record(Reader& rd) {
  FlowStepRecord r;
  r.applied.force_world_N = rd.get_vector();
  r.applied.torque_body_Nm = rd.get_vector();
  r.loads.force_world_N = rd.get_vector();
  r.loads.torque_body_Nm = rd.get_vector();
  r.footprint_m = rd.get<double>();
  r.max_ground_wind_mps = rd.get<double>();
  r.inner_iterations = rd.get<std::int32_t>();
  r.residual_evaluations = rd.get<std::int32_t>();
  r.first_residual = rd.get<double>();
  r.final_residual = rd.get<double>();
  r.inner_stop = rd.get<std::int32_t>();
  r.sub_iterations = rd.get<std::int32_t>();
  r.load_change = rd.get<double>();
  r.hlle_faces = rd.get<std::int32_t>();
  return r;
}

std::uint32_t record_bytes() {
  Writer w;
  put_record(w, FlowStepRecord{});
  return static_cast<std::uint32_t>(w.bytes.size());
}

void put_texts(Writer& w, const InputTexts& texts) {
  w.put(static_cast<std::uint64_t>(texts.size()));
  for (const auto& [name, value] : texts) {
    w.put_text(name);
    w.put_text(value);
  }
}

InputTexts get_texts(Reader& rd) {
  InputTexts texts;
  const auto n = rd.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    std::string name = rd.get_text();
    if (!texts.emplace(std::move(name), rd.get_text()).second) {
      throw std::out_of_range(fmt::format("{} names an input twice", rd.what));
    }
  }
  return texts;
}

// Reads one section's payload, which must fill the section exactly.
void read_section(const SectionId& id, Reader& rd, Checkpoint& c) {
  if (id.tag == kCaseKeys.tag) {
    c.inputs.case_keys = get_texts(rd);
  } else if (id.tag == kDerived.tag) {
    c.inputs.derived = get_texts(rd);
  } else if (id.tag == kRecords.tag) {
    const auto n = rd.get<std::uint64_t>();
    if (const auto size = rd.get<std::uint32_t>(); size != record_bytes()) {
      throw std::out_of_range(fmt::format("{} has records of {} bytes (this build's: {})", rd.what, size, record_bytes()));
    }
    if (n > (rd.end - rd.at) / record_bytes()) throw std::out_of_range(fmt::format("{} ends early", rd.what));
    c.records.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) c.records.push_back(get_record(rd));
  } else if (id.tag == kFlow.tag) {
    const auto vars = rd.get<std::uint64_t>();
    const auto cells = rd.get<std::uint64_t>();
    if (vars != 5) throw std::out_of_range(fmt::format("{} holds {} variables per cell, not 5", rd.what, vars));
    if (cells > (rd.end - rd.at) / (5 * sizeof(double))) throw std::out_of_range(fmt::format("{} ends early", rd.what));
    c.q.resize(5, static_cast<Eigen::Index>(cells));
    if (cells > 0) std::memcpy(c.q.data(), rd.bytes.data() + rd.at, sizeof(double) * 5 * cells);
    rd.at += sizeof(double) * 5 * cells;
  }
  if (rd.at != rd.end) throw std::out_of_range(fmt::format("{} holds bytes beyond what it says", rd.what));
}

}  // namespace

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t grid_content_hash(const evtol::sliding::DomainTree& tree) {
  std::uint64_t h = fnv1a("grid");
  const auto add = [&h](const auto& v) {
    h = fnv1a(std::string_view(reinterpret_cast<const char*>(v.data()), sizeof(v[0]) * v.size()), h);
  };
  for (const evtol::sliding::Domain& d : tree.domains()) {
    h = fnv1a(d.name, h);
    h = fnv1a(d.interface_tag_in_self + "|" + d.interface_tag_in_parent, h);
    const evtol::mgfv::Mesh& m = d.mesh;
    add(m.nodes().x);
    add(m.nodes().y);
    add(m.nodes().z);
    add(m.cell_types());
    add(m.cell_offsets());
    add(m.cell_node_indices());
    add(m.face_tags());
    for (const std::string& t : m.tag_names()) h = fnv1a(t + "|", h);
  }
  return h;
}

std::vector<InputDifference> restart_differences(const RunInputs& checkpoint, const RunInputs& run,
                                                 const std::function<bool(const std::string&)>& may_change) {
  std::vector<InputDifference> out;
  const auto compare = [&out](const InputTexts& a, const InputTexts& b, const auto& allowed) {
    std::map<std::string, InputDifference> both;
    for (const auto& [name, value] : a) both[name].checkpoint = value;
    for (const auto& [name, value] : b) both[name].run = value;
    for (auto& [name, d] : both) {
      if (d.checkpoint == d.run || allowed(name)) continue;
      d.name = name;
      out.push_back(std::move(d));
    }
  };
  compare(checkpoint.case_keys, run.case_keys, may_change);
  compare(checkpoint.derived, run.derived, [](const std::string&) { return false; });
  return out;
}

std::filesystem::path checkpoint_name(long steps) { return fmt::format("step_{:08d}.ckpt", steps); }

std::uint32_t checkpoint_format_version() { return kFormat; }

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c, const WriteProgress& progress) {
  Writer w;
  w.bytes.insert(w.bytes.end(), std::begin(kMagic), std::end(kMagic));
  w.put(kFormat);
  w.put(static_cast<std::uint32_t>(std::size(kSections)));
  std::size_t s = w.begin_section(kCaseKeys);
  put_texts(w, c.inputs.case_keys);
  w.end_section(s);
  s = w.begin_section(kDerived);
  put_texts(w, c.inputs.derived);
  w.end_section(s);
  s = w.begin_section(kRecords);
  w.put(static_cast<std::uint64_t>(c.records.size()));
  w.put(record_bytes());
  for (const FlowStepRecord& r : c.records) put_record(w, r);
  w.end_section(s);
  s = w.begin_section(kFlow);
  w.put(static_cast<std::uint64_t>(c.q.rows()));
  w.put(static_cast<std::uint64_t>(c.q.cols()));
  const auto* q = reinterpret_cast<const char*>(c.q.data());
  w.bytes.insert(w.bytes.end(), q, q + sizeof(double) * static_cast<std::size_t>(c.q.size()));
  w.end_section(s);
  w.put(fnv1a(std::string_view(w.bytes.data(), w.bytes.size())));

  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw CheckpointError(fmt::format("{}: cannot be created", tmp.string()));
  const auto fail = [&](const std::string& what) {
    ::close(fd);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);  // no partial file left behind, under any name
    return CheckpointError(fmt::format("{}: {}", file.string(), what));
  };
  constexpr std::size_t chunk = 256 * 1024;
  std::size_t done = 0;
  while (done < w.bytes.size()) {
    if (progress && done > 0) progress(done, w.bytes.size());
    const ssize_t n = ::write(fd, w.bytes.data() + done, std::min(chunk, w.bytes.size() - done));
    if (n <= 0) throw fail(fmt::format("write failed after {} of {} bytes ({}); the checkpoints before it are kept", done,
                                       w.bytes.size(), n < 0 ? std::strerror(errno) : "nothing written"));
    done += static_cast<std::size_t>(n);
  }
  // On disk before the rename makes it the checkpoint.
  if (::fsync(fd) != 0) throw fail("could not be flushed to disk");
  if (::close(fd) != 0) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw CheckpointError(fmt::format("{}: could not be closed", file.string()));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw CheckpointError(fmt::format("{}: could not be renamed into place: {}", file.string(), ec.message()));
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: cannot be read", file.string()));
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_checkpoint(bytes, file.string());
}

Checkpoint parse_checkpoint(const std::vector<char>& bytes, const std::string& name) {
  const std::filesystem::path file = name;
  const std::size_t header = sizeof(kMagic) + 2 * sizeof(std::uint32_t);
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw CheckpointError(fmt::format("{}: not a checkpoint of evtol fly", file.string()));
  }
  if (bytes.size() < header + sizeof(std::uint64_t)) {
    throw CheckpointError(fmt::format("{}: truncated ({} bytes)", file.string(), bytes.size()));
  }
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a(std::string_view(bytes.data(), body))) {
    throw CheckpointError(fmt::format("{}: the checksum does not match (a damaged or truncated file)", file.string()));
  }
  Checkpoint c;
  try {
    Reader rd(bytes, sizeof(kMagic), body, "the header");
    if (const auto v = rd.get<std::uint32_t>(); v != kFormat) {
      throw CheckpointError(fmt::format("{}: format version {} (this build reads {})", file.string(), v, kFormat));
    }
    const auto count = rd.get<std::uint32_t>();
    std::vector<std::string_view> seen;
    for (std::uint32_t i = 0; i < count; ++i) {
      rd.need(4);
      const std::string tag(bytes.data() + rd.at, 4);
      rd.at += 4;
      const auto version = rd.get<std::uint32_t>();
      const auto size = rd.get<std::uint64_t>();
      rd.need(size);
      const SectionId* id = nullptr;
      for (const SectionId& s : kSections) id = s.tag == tag ? &s : id;
      if (id == nullptr) throw std::out_of_range(fmt::format("a section '{}' that this build does not know", tag));
      if (std::find(seen.begin(), seen.end(), id->tag) != seen.end()) {
        throw std::out_of_range(fmt::format("the section '{}' twice", tag));
      }
      if (version != id->version) {
        throw CheckpointError(fmt::format("{}: section '{}' of version {} (this build reads {})", file.string(), tag,
                                          version, id->version));
      }
      seen.push_back(id->tag);
      Reader section(bytes, rd.at, rd.at + size, fmt::format("the section '{}'", tag));
      read_section(*id, section, c);
      rd.at += size;
    }
    for (const SectionId& s : kSections) {
      if (std::find(seen.begin(), seen.end(), s.tag) == seen.end()) {
        throw std::out_of_range(fmt::format("no section '{}'", s.tag));
      }
    }
    if (rd.at != body) throw std::out_of_range("bytes after the last section");
  } catch (const std::out_of_range& e) {
    throw CheckpointError(fmt::format("{}: {}", file.string(), e.what()));
  }
  return c;
}

std::optional<std::filesystem::path> latest_checkpoint(const std::filesystem::path& dir) {
  std::optional<std::filesystem::path> best;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("step_") || e.path().extension() != ".ckpt") continue;
    if (!best || name > best->filename().string()) best = e.path();
  }
  return best;
}

}  // namespace evtol::fsi
