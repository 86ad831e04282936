#pragma once
// A TOML case file with the checks a user needs: every key is read through a typed getter that
// says what it expects, `--set key=value` overrides are applied on top, and whatever the case
// holds that nothing read is an error (a misspelt key must not be ignored silently). Every error
// names the file, the line, the key and what was expected. A case may start from another one
// (`base = "other.toml"`, relative to the case's folder) and change only what differs.
#include <array>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace evtol::app {

/// A case that cannot be used; what() is the one-line message for the user.
class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Accepted range of a number, and how to say it.
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  std::string text = "a number";

  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true, "a positive number"}; }
  static Bounds non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, "a number >= 0"}; }
  static Bounds between(double lo, double hi);
  [[nodiscard]] bool contains(double x) const;
};

class CaseFile {
 public:
  /// Parses a file (and its `base` chain); a syntax error becomes a CaseError with its line.
  static CaseFile from_file(const std::filesystem::path& path);
  /// Parses text that stands for a file (an embedded default case), named `source`.
  static CaseFile from_string(std::string_view text, std::string source);

  /// Applies `key=value` overrides (value in TOML syntax; a bare word is taken as a string).
  void apply_overrides(const std::vector<std::string>& assignments);

  [[nodiscard]] double number(const std::string& key, const Bounds& bounds = {});
  [[nodiscard]] double number_or(const std::string& key, double fallback, const Bounds& bounds = {});
  [[nodiscard]] bool boolean_or(const std::string& key, bool fallback);
  [[nodiscard]] std::string choice_or(const std::string& key, const std::string& fallback,
                                      const std::vector<std::string>& allowed);
  [[nodiscard]] std::string text(const std::string& key);
  [[nodiscard]] std::array<double, 3> vector3(const std::string& key, const Bounds& bounds = {});
  /// A non-empty array of numbers, each within bounds; the fallback when the key is absent.
  [[nodiscard]] std::vector<double> numbers_or(const std::string& key, const std::vector<double>& fallback,
                                               const Bounds& bounds = {});
  [[nodiscard]] bool has(const std::string& key) const;
  /// The names of the tables directly under `section` (e.g. the tags under [boundary]), over
  /// the whole `base` chain and the overrides, sorted.
  [[nodiscard]] std::vector<std::string> table_names(const std::string& section) const;

  /// Throws a CaseError for the first key that no getter read.
  void reject_unknown_keys() const;

  /// A CaseError located at `key` (for checks that involve several values).
  [[nodiscard]] CaseError error_at(const std::string& key, const std::string& what) const;

  /// The case's own name (the last file of a `base` chain, not the `--set` layer).
  [[nodiscard]] const std::string& source() const {
    return layers_.size() > 1 && layers_.back().source == "--set" ? layers_[layers_.size() - 2].source
                                                                   : layers_.back().source;
  }
  /// The folder that relative paths in the case refer to.
  [[nodiscard]] std::filesystem::path folder() const;

 private:
  // One file of a `base` chain, or the `--set` overrides on top. Later layers win.
  struct Layer {
    toml::table table;
    std::string source;
  };
  struct Found {
    const toml::node* node = nullptr;
    const Layer* layer = nullptr;
  };

  explicit CaseFile(std::vector<Layer> layers) : layers_(std::move(layers)) {}
  static CaseFile from_file_chain(const std::filesystem::path& path, int depth);

  [[nodiscard]] Found find_in_layers(const std::string& key) const;
  [[nodiscard]] const toml::node* find(const std::string& key) const { return find_in_layers(key).node; }
  [[nodiscard]] std::string where(const std::string& key) const;
  [[nodiscard]] CaseError missing(const std::string& key, const std::string& expected) const;
  [[nodiscard]] std::vector<double> read_numbers(const std::string& key, std::size_t min_size, std::size_t max_size,
                                                 const std::string& expected, const Bounds& bounds);
  [[nodiscard]] double checked_number(const std::string& key, const toml::node& node, const Bounds& bounds) const;
  void collect_unknown(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) const;

  std::vector<Layer> layers_;
  std::set<std::string> read_;                         // keys some getter asked for
  std::map<std::string, std::string> overrides_;       // key -> the `--set` text that put it there
};

}  // namespace evtol::app
