// Case files: typed reads, overrides, and errors that name where and what.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "case_file.hpp"

using evtol::app::Bounds;
using evtol::app::CaseError;
using evtol::app::CaseFile;

namespace {

const char* text =
    "[a]\n"
    "x = 2.5\n"
    "n = 3\n"
    "v = [1.0, 2.0, 3.0]\n"
    "mode = \"fast\"\n"
    "[a.b]\n"
    "flag = true\n";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("typed reads accept integers as numbers and check bounds", "[app][case]") {
  CaseFile c = CaseFile::from_string(text, "t.toml");
  CHECK(c.number("a.x", Bounds::positive()) == 2.5);
  CHECK(c.number("a.n") == 3.0);
  CHECK(c.vector3("a.v") == std::array<double, 3>{1.0, 2.0, 3.0});
  CHECK(c.choice_or("a.mode", "slow", {"slow", "fast"}) == "fast");
  CHECK(c.boolean_or("a.b.flag", false));
  CHECK(c.number_or("a.missing", 7.0) == 7.0);
  CHECK_NOTHROW(c.reject_unknown_keys());
}

TEST_CASE("errors name the file, the line, the key and what was expected", "[app][case]") {
  CaseFile c = CaseFile::from_string(text, "t.toml");
  CHECK(message_of([&] { (void)c.number("a.x", Bounds::between(0.0, 1.0)); }) ==
        "t.toml:2: key 'a.x': expected a number in [0, 1], got 2.5");
  CHECK(message_of([&] { (void)c.number("a.mode"); }) == "t.toml:5: key 'a.mode': expected a number, got a string");
  CHECK(message_of([&] { (void)c.choice_or("a.mode", "slow", {"slow"}); }) ==
        "t.toml:5: key 'a.mode': expected one of \"slow\", got \"fast\"");
  CHECK(message_of([&] { (void)c.number("a.y"); }) ==
        "t.toml: missing key 'a.y' (expected a number); [a] has: mode, n, v, x");
}

TEST_CASE("a key that nothing reads is refused with its line", "[app][case]") {
  CaseFile c = CaseFile::from_string(text, "t.toml");
  (void)c.number("a.x");
  (void)c.number("a.n");
  (void)c.vector3("a.v");
  (void)c.boolean_or("a.b.flag", false);
  CHECK(message_of([&] { c.reject_unknown_keys(); }) == "t.toml:5: unknown key 'a.mode' (expected one of: n, v, x)");
}

TEST_CASE("overrides replace values, add keys and say where they came from", "[app][case]") {
  CaseFile c = CaseFile::from_string(text, "t.toml");
  c.apply_overrides({"a.x=0.5", "a.mode=slow", "a.b.flag=false", "c.d=-1"});
  CHECK(c.number("a.x") == 0.5);
  CHECK(c.choice_or("a.mode", "fast", {"slow", "fast"}) == "slow");
  CHECK_FALSE(c.boolean_or("a.b.flag", true));
  CHECK(message_of([&] { (void)c.number("c.d", Bounds::positive()); }) ==
        "--set c.d=-1: key 'c.d': expected a positive number, got -1");
  CHECK(message_of([&] { c.apply_overrides({"a.n.y=1"}); }) == "--set a.n.y=1: 'a.n' is an integer in t.toml, not a table");
  CHECK(message_of([&] { c.apply_overrides({"novalue"}); }).rfind("--set novalue: expected key=value", 0) == 0);
}

TEST_CASE("a syntax error gives the line and column", "[app][case]") {
  CHECK(message_of([] { (void)CaseFile::from_string("[a]\nx = [1,\n", "bad.toml"); }).rfind("bad.toml:", 0) == 0);
}

TEST_CASE("a case starts from its base and names the file each value came from", "[app][case]") {
  const auto dir = std::filesystem::temp_directory_path() / "evtol-case-base-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.toml") << "[a]\nx = 1.0\ny = 2.0\n";
  std::ofstream(dir / "child.toml") << "base = \"base.toml\"\n[a]\ny = -3.0\nz = 4.0\n";
  CaseFile c = CaseFile::from_file(dir / "child.toml");
  CHECK(c.number("a.x") == 1.0);
  CHECK(c.number("a.z") == 4.0);
  const std::string child = (dir / "child.toml").string();
  const std::string base = (dir / "base.toml").string();
  CHECK(message_of([&] { (void)c.number("a.y", Bounds::positive()); }) ==
        child + ":3: key 'a.y': expected a positive number, got -3");
  CHECK(message_of([&] { c.reject_unknown_keys(); }).empty());
  CaseFile d = CaseFile::from_file(dir / "child.toml");
  (void)d.number("a.y");
  (void)d.number("a.z");
  CHECK(message_of([&] { d.reject_unknown_keys(); }) == base + ":2: unknown key 'a.x' (expected one of: y, z)");
  std::filesystem::remove_all(dir);
}
