// The checkpoint file (fsi/checkpoint.hpp) without a flight: it reads back what was written
// bit for bit; every damaged byte of the header and of sampled places of the body, every
// truncation, an older format and a section of another version are refused with the file's
// name; and the restart rule names exactly the inputs that differ.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <csignal>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "fsi/checkpoint.hpp"

namespace fsi = evtol::fsi;

namespace {

std::filesystem::path test_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("evtol_checkpoint_test_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

fsi::Checkpoint sample() {
  fsi::Checkpoint c;
  c.inputs.case_keys = {{"cfd.courant", "0.5"}, {"control.gains", "\"tuned\""}, {"flight.end_time_s", "0.02"}};
  c.inputs.derived = {{"aero", "disk"}, {"cells", "7"}};
  for (int n = 0; n < 3; ++n) {
    fsi::FlowStepRecord r;
    r.applied.force_world_N = Eigen::Vector3d(n, 2.0 * n, -1.0 / (n + 1));
    r.loads.torque_body_Nm = Eigen::Vector3d(0.1, 0.2, 0.3 * n);
    r.footprint_m = 1.5 * n;
    r.inner_iterations = 10 + n;
    r.residual_evaluations = 20 + n;
    r.first_residual = 1e-3;
    r.final_residual = 1e-5 / (n + 1);
    r.inner_stop = n;
    r.load_change = 0.25;
    r.hlle_faces = 3 * n;
    c.records.push_back(r);
  }
  c.q.resize(5, 7);
  for (Eigen::Index i = 0; i < c.q.size(); ++i) c.q.data()[i] = 1.0 + 1.0 / static_cast<double>(i + 3);
  return c;
}

std::vector<char> bytes_of(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& f, const std::vector<char>& b) {
  std::ofstream out(f, std::ios::binary | std::ios::trunc);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
}

// The checksum closes the file: a test that edits a field on purpose writes a new one.
void reseal(std::vector<char>& b) {
  const std::size_t body = b.size() - sizeof(std::uint64_t);
  const std::uint64_t sum = fsi::fnv1a(std::string_view(b.data(), body));
  std::memcpy(b.data() + body, &sum, sizeof sum);
}

}  // namespace

TEST_CASE("a checkpoint reads back what was written, bit for bit", "[cfd][checkpoint]") {
  const auto dir = test_dir("roundtrip");
  const fsi::Checkpoint c = sample();
  const auto file = dir / fsi::checkpoint_name(3);
  fsi::write_checkpoint(file, c);
  CHECK_FALSE(std::filesystem::exists(file.string() + ".tmp"));
  const fsi::Checkpoint r = fsi::read_checkpoint(file);
  CHECK(r.inputs.case_keys == c.inputs.case_keys);
  CHECK(r.inputs.derived == c.inputs.derived);
  REQUIRE(r.records.size() == c.records.size());
  for (std::size_t n = 0; n < c.records.size(); ++n) {
    CHECK(r.records[n].applied.force_world_N == c.records[n].applied.force_world_N);
    CHECK(r.records[n].loads.torque_body_Nm == c.records[n].loads.torque_body_Nm);
    CHECK(r.records[n].footprint_m == c.records[n].footprint_m);
    CHECK(r.records[n].inner_iterations == c.records[n].inner_iterations);
    CHECK(r.records[n].residual_evaluations == c.records[n].residual_evaluations);
    CHECK(r.records[n].final_residual == c.records[n].final_residual);
    CHECK(r.records[n].inner_stop == c.records[n].inner_stop);
    CHECK(r.records[n].load_change == c.records[n].load_change);
    CHECK(r.records[n].hlle_faces == c.records[n].hlle_faces);
  }
  REQUIRE(r.q.cols() == c.q.cols());
  CHECK(std::memcmp(r.q.data(), c.q.data(), sizeof(double) * static_cast<std::size_t>(c.q.size())) == 0);
}

TEST_CASE("a damaged or truncated checkpoint is refused with the file's name", "[cfd][checkpoint]") {
  const auto dir = test_dir("damaged");
  const auto good = dir / "good.ckpt";
  fsi::write_checkpoint(good, sample());
  const std::vector<char> bytes = bytes_of(good);
  const auto bad = dir / "bad.ckpt";
  // Every byte of the header and of the first section's header, then every 7th byte to the end
  // (the checksum included): a flipped bit anywhere is refused.
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < 40; ++i) offsets.push_back(i);
  for (std::size_t i = 40; i < bytes.size(); i += 7) offsets.push_back(i);
  offsets.push_back(bytes.size() - 1);
  for (const std::size_t at : offsets) {
    std::vector<char> b = bytes;
    b[at] = static_cast<char>(b[at] ^ 0x10);
    write_bytes(bad, b);
    INFO("byte " << at << " of " << bytes.size());
    CHECK_THROWS_WITH(fsi::read_checkpoint(bad), Catch::Contains("bad.ckpt"));
  }
  for (const std::size_t size : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{20}, bytes.size() / 2,
                                 bytes.size() - 8, bytes.size() - 1}) {
    write_bytes(bad, std::vector<char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(size)));
    INFO("truncated to " << size << " bytes");
    CHECK_THROWS_WITH(fsi::read_checkpoint(bad), Catch::Contains("bad.ckpt"));
  }
  CHECK_THROWS_WITH(fsi::read_checkpoint(dir / "missing.ckpt"), Catch::Contains("missing.ckpt") && Catch::Contains("cannot be read"));
}

TEST_CASE("a checkpoint of another format or section version is refused with its version", "[cfd][checkpoint]") {
  const auto dir = test_dir("versions");
  const auto file = dir / "old.ckpt";
  fsi::write_checkpoint(file, sample());
  std::vector<char> b = bytes_of(file);
  // The format version follows the 8-byte magic: a format-2 file, sealed as such, says so.
  std::uint32_t v = 2;
  std::memcpy(b.data() + 8, &v, sizeof v);
  reseal(b);
  write_bytes(file, b);
  CHECK_THROWS_WITH(fsi::read_checkpoint(file), Catch::Contains("old.ckpt") && Catch::Contains("format version 2") &&
                                                    Catch::Contains(fmt::format("reads {}", fsi::checkpoint_format_version())));
  // The first section's version follows its tag (bytes 16-19): a record layout of another
  // version is refused naming the section.
  fsi::write_checkpoint(file, sample());
  b = bytes_of(file);
  REQUIRE(std::string(b.data() + 16, 4) == "CASE");
  v = 9;
  std::memcpy(b.data() + 20, &v, sizeof v);
  reseal(b);
  write_bytes(file, b);
  CHECK_THROWS_WITH(fsi::read_checkpoint(file), Catch::Contains("section 'CASE' of version 9"));
  // The records of the builds before hlle_faces (RECS version 1) are refused with their version:
  // their case keys lack the flux keys (cfd.low_mach, ...) that a restart compares anyway.
  fsi::write_checkpoint(file, sample());
  b = bytes_of(file);
  std::size_t at = 16;  // the sections after the magic, the format and the count
  while (std::string(b.data() + at, 4) != "RECS") {
    std::uint64_t size = 0;
    std::memcpy(&size, b.data() + at + 8, sizeof size);
    at += 16 + size;
    REQUIRE(at + 16 < b.size());
  }
  v = 1;
  std::memcpy(b.data() + at + 4, &v, sizeof v);
  reseal(b);
  write_bytes(file, b);
  CHECK_THROWS_WITH(fsi::read_checkpoint(file), Catch::Contains("section 'RECS' of version 1 (this build reads 2)"));
  // An unknown section's tag.
  fsi::write_checkpoint(file, sample());
  b = bytes_of(file);
  std::memcpy(b.data() + 16, "XYZW", 4);
  reseal(b);
  write_bytes(file, b);
  CHECK_THROWS_WITH(fsi::read_checkpoint(file), Catch::Contains("'XYZW'") && Catch::Contains("does not know"));
}

TEST_CASE("a restart is refused for exactly the inputs that differ", "[cfd][checkpoint][restart]") {
  const fsi::RunInputs a = sample().inputs;
  const auto none = [](const std::string&) { return false; };
  CHECK(fsi::restart_differences(a, a, none).empty());

  fsi::RunInputs b = a;
  b.case_keys["cfd.courant"] = "0.6";
  b.case_keys["flight.end_time_s"] = "0.03";
  b.case_keys["flight.target_change.at_altitude_m"] = "6";
  b.case_keys.erase("control.gains");
  b.derived["cells"] = "8";
  const auto end_time_may_change = [](const std::string& k) { return k == "flight.end_time_s"; };
  const std::vector<fsi::InputDifference> d = fsi::restart_differences(a, b, end_time_may_change);
  REQUIRE(d.size() == 4);
  CHECK(d[0].name == "cfd.courant");
  CHECK(d[0].checkpoint == "0.5");
  CHECK(d[0].run == "0.6");
  CHECK(d[1].name == "control.gains");
  CHECK_FALSE(d[1].run.has_value());
  CHECK(d[2].name == "flight.target_change.at_altitude_m");
  CHECK_FALSE(d[2].checkpoint.has_value());
  // The derived inputs are never allowed to change, whatever the rule says of their names.
  CHECK(d[3].name == "cells");
  const auto all = [](const std::string&) { return true; };
  REQUIRE(fsi::restart_differences(a, b, all).size() == 1);
}

TEST_CASE("a checkpoint that cannot be written whole keeps the one before and leaves no partial file",
          "[cfd][checkpoint]") {
  const auto dir = test_dir("full_disk");
  const auto file = dir / "step.ckpt";
  fsi::write_checkpoint(file, sample());
  const std::vector<char> before = bytes_of(file);
  fsi::Checkpoint big = sample();
  big.q.setConstant(5, 20000, 1.0);  // 800 kB, over the limit below
  // A file-size limit stands for a full disk: the write fails with EFBIG (SIGXFSZ ignored, as
  // `evtol` does) part way.
  struct rlimit old {};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 100000;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string message;
  try {
    fsi::write_checkpoint(file, big);
  } catch (const fsi::CheckpointError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  CHECK_THAT(message, Catch::Contains("step.ckpt") && Catch::Contains("write failed after") &&
                          Catch::Contains("the checkpoints before it are kept"));
  CHECK(bytes_of(file) == before);
  CHECK_FALSE(std::filesystem::exists(file.string() + ".tmp"));
  CHECK(fsi::read_checkpoint(file).records.size() == sample().records.size());
}

TEST_CASE("a checkpoint with no cells reads back with no cells", "[cfd][checkpoint]") {
  // Found by fuzz_checkpoint (fuzz/regressions/fuzz_checkpoint/empty_flow_state.bin): an empty
  // state was copied from a null pointer.
  const auto dir = test_dir("empty");
  fsi::Checkpoint c = sample();
  c.q.resize(5, 0);
  fsi::write_checkpoint(dir / "empty.ckpt", c);
  CHECK(fsi::read_checkpoint(dir / "empty.ckpt").q.cols() == 0);
}
