#include "cfd/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace evtol::cfd {
namespace {

constexpr char kMagic[8] = {'E', 'V', 'T', 'O', 'L', 'C', 'K', 'P'};
constexpr std::uint32_t kVersion = 2;  // 2: records hold the residual evaluations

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
  std::vector<char> bytes;
};

class Reader {
 public:
  Reader(const std::vector<char>& b, const std::filesystem::path& f) : bytes(b), file(f) {}
  template <class T>
  T get() {
    if (at + sizeof(T) > bytes.size()) throw CheckpointError(fmt::format("{}: truncated", file.string()));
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
  const std::vector<char>& bytes;
  const std::filesystem::path& file;
  std::size_t at = 0;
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
  return r;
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

std::filesystem::path checkpoint_name(long steps) { return fmt::format("step_{:08d}.ckpt", steps); }

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  Writer w;
  w.bytes.insert(w.bytes.end(), std::begin(kMagic), std::end(kMagic));
  w.put(kVersion);
  w.put(c.fingerprint);
  w.put(static_cast<std::int64_t>(c.records.size()));
  for (const FlowStepRecord& r : c.records) put_record(w, r);
  w.put(static_cast<std::int64_t>(c.q.cols()));
  const auto* q = reinterpret_cast<const char*>(c.q.data());
  w.bytes.insert(w.bytes.end(), q, q + sizeof(double) * static_cast<std::size_t>(c.q.size()));
  w.put(fnv1a(std::string_view(w.bytes.data(), w.bytes.size())));

  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw CheckpointError(fmt::format("{}: cannot be created", tmp.string()));
  std::size_t done = 0;
  while (done < w.bytes.size()) {
    const ssize_t n = ::write(fd, w.bytes.data() + done, w.bytes.size() - done);
    if (n <= 0) {
      ::close(fd);
      throw CheckpointError(fmt::format("{}: write failed (disk full?)", tmp.string()));
    }
    done += static_cast<std::size_t>(n);
  }
  // On disk before the rename makes it the checkpoint.
  if (::fsync(fd) != 0 || ::close(fd) != 0) throw CheckpointError(fmt::format("{}: could not be flushed", tmp.string()));
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw CheckpointError(fmt::format("{}: could not be renamed into place: {}", file.string(), ec.message()));
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: cannot be read", file.string()));
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < sizeof(kMagic) + sizeof(std::uint64_t) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw CheckpointError(fmt::format("{}: not a checkpoint of evtol fly", file.string()));
  }
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a(std::string_view(bytes.data(), body))) {
    throw CheckpointError(fmt::format("{}: the checksum does not match (a damaged or truncated file)", file.string()));
  }
  Reader rd(bytes, file);
  rd.at = sizeof(kMagic);
  if (const auto v = rd.get<std::uint32_t>(); v != kVersion) {
    throw CheckpointError(fmt::format("{}: version {} (this build reads {})", file.string(), v, kVersion));
  }
  Checkpoint c;
  c.fingerprint = rd.get<std::uint64_t>();
  const auto n = rd.get<std::int64_t>();
  if (n < 0) throw CheckpointError(fmt::format("{}: a negative step count", file.string()));
  for (std::int64_t i = 0; i < n; ++i) c.records.push_back(get_record(rd));
  const auto cells = rd.get<std::int64_t>();
  if (cells < 0 || rd.at + sizeof(double) * 5 * static_cast<std::size_t>(cells) != body) {
    throw CheckpointError(fmt::format("{}: the flow state's size does not match the file", file.string()));
  }
  c.q.resize(5, cells);
  std::memcpy(c.q.data(), bytes.data() + rd.at, sizeof(double) * 5 * static_cast<std::size_t>(cells));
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

}  // namespace evtol::cfd
