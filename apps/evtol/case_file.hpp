#pragma once
// A TOML case file with the checks a user needs: every key is read through a typed getter that
// says what it expects, `--set key=value` overrides are applied on top, and whatever the case
// holds that nothing read is an error (a misspelt key must not be ignored silently). Every error
// names the file, the line, the key and what was expected. A case may start from another one
// (`base = "other.toml"`, relative to the case's folder) and change only what differs.
//
// A case may be bound to a registry of its keys (case_keys.hpp): its getters then take each
// key's accepted values from there, and refuse a key that is not registered. Either way the
// case keeps what every key read came to (defaults and `--set` included), in one canonical
// text per key: what a checkpoint stores and a restart compares.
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

struct KeySpec;
enum class KeyKind;  // case_keys.hpp

class CaseFile {
 public:
  /// Finds a key's entry in a registry; null for a key that is not registered.
  using Registry = const KeySpec* (*)(std::string_view key);

  /// Parses a file (and its `base` chain); a syntax error becomes a CaseError with its line.
  static CaseFile from_file(const std::filesystem::path& path);
  /// Parses text that stands for a file (an embedded default case), named `source`.
  static CaseFile from_string(std::string_view text, std::string source);

  /// Applies `key=value` overrides (value in TOML syntax; a bare word is taken as a string).
  void apply_overrides(const std::vector<std::string>& assignments);

  /// Binds the case to a registry: the getters without bounds or choices take them from it,
  /// those with them, and any key the registry lacks, throw std::logic_error (a reader's
  /// mistake, not the user's).
  void bind_registry(Registry registry) { registry_ = registry; }

  // Getters. Without a registry, the ones without bounds accept any number.
  [[nodiscard]] double number(const std::string& key);
  [[nodiscard]] double number(const std::string& key, const Bounds& bounds);
  [[nodiscard]] double number_or(const std::string& key, double fallback);
  [[nodiscard]] double number_or(const std::string& key, double fallback, const Bounds& bounds);
  /// A whole number within the registry's bounds (registered keys only).
  [[nodiscard]] long integer_or(const std::string& key, long fallback);
  [[nodiscard]] bool boolean_or(const std::string& key, bool fallback);
  /// One of the registry's choices (registered keys only).
  [[nodiscard]] std::string choice_or(const std::string& key, const std::string& fallback);
  [[nodiscard]] std::string choice_or(const std::string& key, const std::string& fallback,
                                      const std::vector<std::string>& allowed);
  [[nodiscard]] std::string text(const std::string& key);
  [[nodiscard]] std::array<double, 3> vector3(const std::string& key);
  [[nodiscard]] std::array<double, 3> vector3(const std::string& key, const Bounds& bounds);
  /// Three numbers within the registry's bounds, or the fallback when absent (registered keys).
  [[nodiscard]] std::array<double, 3> vector3_or(const std::string& key, const std::array<double, 3>& fallback);
  /// A non-empty array of numbers, each within bounds; the fallback when the key is absent.
  [[nodiscard]] std::vector<double> numbers_or(const std::string& key, const std::vector<double>& fallback);
  [[nodiscard]] std::vector<double> numbers_or(const std::string& key, const std::vector<double>& fallback,
                                               const Bounds& bounds);
  [[nodiscard]] bool has(const std::string& key) const;
  /// The names of the tables directly under `section` (e.g. the tags under [boundary]), over
  /// the whole `base` chain and the overrides, sorted.
  [[nodiscard]] std::vector<std::string> table_names(const std::string& section) const;

  /// Throws a CaseError for the first key that no getter read.
  void reject_unknown_keys() const;

  /// What each key read came to, as canonical text (numbers in their shortest exact form,
  /// strings quoted, arrays bracketed), defaults included; sorted by key.
  [[nodiscard]] const std::map<std::string, std::string>& resolved() const { return resolved_; }
  /// The defaults the readers passed, by key (those of the keys read with one).
  [[nodiscard]] const std::map<std::string, std::string>& defaults() const { return defaults_; }
  /// The default a reader passed for the key, as canonical text; none for a required key or
  /// one not read.
  [[nodiscard]] std::optional<std::string> default_of(const std::string& key) const;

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
  // The registry's entry (or bounds) of a key read by a getter of `kind`; none (any number) when
  // no registry is bound. Throws std::logic_error as bind_registry says.
  [[nodiscard]] const KeySpec* registered(const std::string& key, KeyKind kind) const;
  [[nodiscard]] Bounds registered_bounds(const std::string& key, KeyKind kind) const;
  void refuse_explicit(const std::string& key) const;
  void record(const std::string& key, std::string value, std::optional<std::string> fallback);
  double number_in(const std::string& key, const Bounds& bounds);
  double number_or_in(const std::string& key, double fallback, const Bounds& bounds);
  std::string choice_in(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  std::array<double, 3> vector3_in(const std::string& key, const Bounds& bounds);
  std::vector<double> numbers_in(const std::string& key, const std::vector<double>& fallback, const Bounds& bounds);
  void collect_unknown(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) const;

  std::vector<Layer> layers_;
  std::set<std::string> read_;                         // keys some getter asked for
  std::map<std::string, std::string> overrides_;       // key -> the `--set` text that put it there
  Registry registry_ = nullptr;
  std::map<std::string, std::string> resolved_;        // key -> canonical value read
  std::map<std::string, std::string> defaults_;        // key -> canonical default passed
};

}  // namespace evtol::app
