#include "case_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "case_keys.hpp"

namespace evtol::app {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

std::string format_number(double x) { return fmt::format("{:g}", x); }

// The canonical texts of resolved(): the shortest text that reads back to the same double.
std::string canonical(double x) { return fmt::format("{}", x); }
std::string canonical(bool b) { return b ? "true" : "false"; }
std::string canonical(const std::string& s) { return fmt::format("\"{}\"", s); }
std::string canonical(const std::vector<double>& v) {
  std::vector<std::string> parts;
  for (const double x : v) parts.push_back(canonical(x));
  return fmt::format("[{}]", fmt::join(parts, ", "));
}

}  // namespace

Bounds Bounds::between(double lo, double hi) {
  return {lo, hi, false, fmt::format("a number in [{:g}, {:g}]", lo, hi)};
}

bool Bounds::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  return x <= hi;
}

CaseFile CaseFile::from_file(const std::filesystem::path& path) { return from_file_chain(path, 0); }

CaseFile CaseFile::from_file_chain(const std::filesystem::path& path, int depth) {
  if (depth > 8) throw CaseError(fmt::format("{}: the chain of 'base' cases is deeper than 8 (a loop?)", path.string()));
  std::ifstream in(path);
  if (!in) throw CaseError(fmt::format("{}: cannot open the case file", path.string()));
  std::stringstream text;
  text << in.rdbuf();
  CaseFile own = from_string(text.str(), path.string());
  const toml::node* base = own.layers_.back().table.get("base");
  if (base == nullptr) return own;
  if (!base->is_string()) {
    throw CaseError(fmt::format("{}:{}: key 'base': expected the path of another case, got {}", path.string(),
                                base->source().begin.line, type_name(*base)));
  }
  const std::filesystem::path base_path = path.parent_path() / base->value<std::string>().value();
  CaseFile chain = from_file_chain(base_path, depth + 1);
  chain.layers_.push_back(std::move(own.layers_.back()));
  chain.read_.insert("base");
  return chain;
}

CaseFile CaseFile::from_string(std::string_view text, std::string source) {
  try {
    toml::table table = toml::parse(text, source);
    std::vector<Layer> layers;
    layers.push_back(Layer{std::move(table), std::move(source)});
    return CaseFile(std::move(layers));
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}:{}: not valid TOML: {}", source, e.source().begin.line,
                                e.source().begin.column, e.description()));
  }
}

std::filesystem::path CaseFile::folder() const { return std::filesystem::path(source()).parent_path(); }

void CaseFile::apply_overrides(const std::vector<std::string>& assignments) {
  for (const std::string& assignment : assignments) {
    const std::size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw CaseError(fmt::format("--set {}: expected key=value, e.g. --set control.interval_s=0.001", assignment));
    }
    const std::string key = assignment.substr(0, eq);
    const std::string text = assignment.substr(eq + 1);
    toml::table parsed;
    try {
      parsed = toml::parse("value = " + text);
    } catch (const toml::parse_error&) {
      parsed.insert_or_assign("value", text);  // a bare word: take it as a string
    }
    if (layers_.back().source != "--set") layers_.push_back(Layer{toml::table{}, "--set"});
    toml::table* table = &layers_.back().table;
    const std::vector<std::string> parts = split_key(key);
    std::string walked;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!walked.empty()) walked += '.';
      walked += parts[i];
      if (const Found below = find_in_layers(walked); below.node != nullptr && !below.node->is_table()) {
        throw CaseError(fmt::format("--set {}: '{}' is {} in {}, not a table", assignment, walked,
                                    type_name(*below.node), below.layer->source));
      }
      toml::node* child = table->get(parts[i]);
      if (child == nullptr) {
        table->insert(parts[i], toml::table{});
        child = table->get(parts[i]);
      }
      table = child->as_table();
      if (table == nullptr) {
        throw CaseError(fmt::format("--set {}: '{}' is {} in {}, not a table", assignment, walked,
                                    type_name(*child), "an earlier --set"));
      }
    }
    table->insert_or_assign(parts.back(), *parsed.get("value"));
    overrides_[key] = assignment;
  }
}

CaseFile::Found CaseFile::find_in_layers(const std::string& key) const {
  const std::vector<std::string> parts = split_key(key);
  for (auto layer = layers_.rbegin(); layer != layers_.rend(); ++layer) {
    const toml::node* node = &layer->table;
    for (const std::string& part : parts) {
      const toml::table* t = node->as_table();
      node = t == nullptr ? nullptr : t->get(part);
      if (node == nullptr) break;
    }
    if (node != nullptr) return Found{node, &*layer};
  }
  return {};
}

bool CaseFile::has(const std::string& key) const {
  return find(key) != nullptr;
}

std::string CaseFile::where(const std::string& key) const {
  const Found found = find_in_layers(key);
  if (found.layer != nullptr && found.layer->source == "--set") {
    if (auto it = overrides_.find(key); it != overrides_.end()) return "--set " + it->second;
  }
  if (found.node != nullptr && found.node->source().begin.line > 0) {
    return fmt::format("{}:{}", found.layer->source, found.node->source().begin.line);
  }
  return found.layer != nullptr ? found.layer->source : source();
}

std::vector<std::string> CaseFile::table_names(const std::string& section) const {
  std::set<std::string> names;
  for (const Layer& layer : layers_) {
    const toml::node* node = &layer.table;
    for (const std::string& part : split_key(section)) {
      const toml::table* t = node->as_table();
      node = t == nullptr ? nullptr : t->get(part);
      if (node == nullptr) break;
    }
    if (node == nullptr || !node->is_table()) continue;
    for (const auto& [k, v] : *node->as_table()) {
      if (!v.is_table()) continue;
      // A key is addressed by its dotted path, so a quoted name with a dot in it ("a.b") could
      // never be told from a nested table: refused where the case names it.
      if (k.str().find('.') != std::string_view::npos) {
        throw CaseError(fmt::format("{}:{}: table name \"{}\" in [{}]: a name may not contain a dot", layer.source,
                                    k.source().begin.line, k.str(), section));
      }
      names.emplace(k.str());
    }
  }
  return {names.begin(), names.end()};
}

CaseError CaseFile::error_at(const std::string& key, const std::string& what) const {
  return CaseError(fmt::format("{}: key '{}': {}", where(key), key, what));
}

CaseError CaseFile::missing(const std::string& key, const std::string& expected) const {
  std::string message = fmt::format("{}: missing key '{}' (expected {})", source(), key, expected);
  // Name what the section does hold, so that a misspelt key is easy to spot.
  const std::size_t dot = key.rfind('.');
  std::set<std::string> present;
  for (const Layer& layer : layers_) {
    const toml::node* section = &layer.table;
    if (dot != std::string::npos) {
      for (const std::string& part : split_key(key.substr(0, dot))) {
        const toml::table* t = section->as_table();
        section = t == nullptr ? nullptr : t->get(part);
        if (section == nullptr) break;
      }
    }
    if (section == nullptr || !section->is_table()) continue;
    for (const auto& [k, v] : *section->as_table()) {
      if (!v.is_table()) present.emplace(k.str());
    }
  }
  {
    if (!present.empty()) {
      message += fmt::format("; [{}] has: {}", dot == std::string::npos ? "" : key.substr(0, dot), fmt::join(present, ", "));
    }
  }
  return CaseError(message);
}

double CaseFile::checked_number(const std::string& key, const toml::node& node, const Bounds& bounds) const {
  if (!node.is_number()) throw error_at(key, fmt::format("expected {}, got {}", bounds.text, type_name(node)));
  const double x = node.value<double>().value();
  if (!bounds.contains(x)) throw error_at(key, fmt::format("expected {}, got {}", bounds.text, format_number(x)));
  return x;
}

const KeySpec* CaseFile::registered(const std::string& key, KeyKind kind) const {
  if (registry_ == nullptr) return nullptr;
  const KeySpec* spec = registry_(key);
  if (spec == nullptr) throw std::logic_error(fmt::format("case key '{}' is read but not registered", key));
  if (spec->kind != kind) {
    throw std::logic_error(fmt::format("case key '{}' is registered as {} but read as {}", key, to_string(spec->kind),
                                       to_string(kind)));
  }
  return spec;
}

Bounds CaseFile::registered_bounds(const std::string& key, KeyKind kind) const {
  const KeySpec* spec = registered(key, kind);
  return spec != nullptr ? spec->bounds : Bounds{};
}

void CaseFile::refuse_explicit(const std::string& key) const {
  if (registry_ != nullptr) {
    if (const KeySpec* spec = registry_(key); spec != nullptr && spec->bounds_from_case) return;
    throw std::logic_error(fmt::format("case key '{}': a registered key takes its accepted values from the registry", key));
  }
}

void CaseFile::record(const std::string& key, std::string value, std::optional<std::string> fallback) {
  resolved_[key] = std::move(value);
  if (fallback) defaults_[key] = std::move(*fallback);
}

std::optional<std::string> CaseFile::default_of(const std::string& key) const {
  if (const auto it = defaults_.find(key); it != defaults_.end()) return it->second;
  return std::nullopt;
}

double CaseFile::number(const std::string& key) {
  return number_in(key, registered_bounds(key, KeyKind::number));
}

double CaseFile::number(const std::string& key, const Bounds& bounds) {
  refuse_explicit(key);
  return number_in(key, bounds);
}

double CaseFile::number_in(const std::string& key, const Bounds& bounds) {
  read_.insert(key);
  const toml::node* node = find(key);
  if (node == nullptr) throw missing(key, bounds.text);
  const double x = checked_number(key, *node, bounds);
  record(key, canonical(x), std::nullopt);
  return x;
}

double CaseFile::number_or(const std::string& key, double fallback) {
  return number_or_in(key, fallback, registered_bounds(key, KeyKind::number));
}

double CaseFile::number_or(const std::string& key, double fallback, const Bounds& bounds) {
  refuse_explicit(key);
  return number_or_in(key, fallback, bounds);
}

double CaseFile::number_or_in(const std::string& key, double fallback, const Bounds& bounds) {
  read_.insert(key);
  const toml::node* node = find(key);
  const double x = node == nullptr ? fallback : checked_number(key, *node, bounds);
  record(key, canonical(x), canonical(fallback));
  return x;
}

long CaseFile::integer_or(const std::string& key, long fallback) {
  const KeySpec* spec = registered(key, KeyKind::integer);
  if (spec == nullptr) throw std::logic_error(fmt::format("case key '{}': integer_or needs a registry", key));
  read_.insert(key);
  const toml::node* node = find(key);
  long v = fallback;
  if (node != nullptr) {
    const double x = checked_number(key, *node, spec->bounds);
    if (x != std::floor(x)) throw error_at(key, fmt::format("expected {}, got {}", spec->bounds.text, format_number(x)));
    v = static_cast<long>(x);
  }
  record(key, fmt::format("{}", v), fmt::format("{}", fallback));
  return v;
}

bool CaseFile::boolean_or(const std::string& key, bool fallback) {
  (void)registered(key, KeyKind::boolean);
  read_.insert(key);
  const toml::node* node = find(key);
  bool b = fallback;
  if (node != nullptr) {
    if (!node->is_boolean()) throw error_at(key, fmt::format("expected true or false, got {}", type_name(*node)));
    b = node->value<bool>().value();
  }
  record(key, canonical(b), canonical(fallback));
  return b;
}

std::string CaseFile::choice_or(const std::string& key, const std::string& fallback) {
  const KeySpec* spec = registered(key, KeyKind::choice);
  if (spec == nullptr) throw std::logic_error(fmt::format("case key '{}': choice_or without choices needs a registry", key));
  return choice_in(key, fallback, spec->choices);
}

std::string CaseFile::choice_or(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  refuse_explicit(key);
  return choice_in(key, fallback, allowed);
}

std::string CaseFile::choice_in(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  read_.insert(key);
  const toml::node* node = find(key);
  const std::string options = fmt::format("one of \"{}\"", fmt::join(allowed, "\", \""));
  std::string value = fallback;
  if (node != nullptr) {
    if (!node->is_string()) throw error_at(key, fmt::format("expected {}, got {}", options, type_name(*node)));
    value = node->value<std::string>().value();
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      throw error_at(key, fmt::format("expected {}, got \"{}\"", options, value));
    }
  }
  record(key, canonical(value), canonical(fallback));
  return value;
}

std::string CaseFile::text(const std::string& key) {
  (void)registered(key, KeyKind::text);
  read_.insert(key);
  const toml::node* node = find(key);
  if (node == nullptr) throw missing(key, "a string");
  if (!node->is_string()) throw error_at(key, fmt::format("expected a string, got {}", type_name(*node)));
  std::string value = node->value<std::string>().value();
  record(key, canonical(value), std::nullopt);
  return value;
}

std::vector<double> CaseFile::read_numbers(const std::string& key, std::size_t min_size, std::size_t max_size,
                                           const std::string& expected, const Bounds& bounds) {
  read_.insert(key);
  const toml::node* node = find(key);
  if (node == nullptr) throw missing(key, expected);
  const toml::array* a = node->as_array();
  if (a == nullptr || a->size() < min_size || a->size() > max_size) {
    throw error_at(key, fmt::format("expected {}, got {}", expected,
                                    a ? fmt::format("{} elements", a->size()) : type_name(*node)));
  }
  std::vector<double> v(a->size());
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_number() || !bounds.contains(e.value<double>().value())) {
      throw error_at(key, fmt::format("expected {}; element {} is {}", expected, i + 1,
                                      e.is_number() ? format_number(e.value<double>().value()) : type_name(e)));
    }
    v[i] = e.value<double>().value();
  }
  return v;
}

std::array<double, 3> CaseFile::vector3(const std::string& key) {
  return vector3_in(key, registered_bounds(key, KeyKind::vector3));
}

std::array<double, 3> CaseFile::vector3(const std::string& key, const Bounds& bounds) {
  refuse_explicit(key);
  return vector3_in(key, bounds);
}

std::array<double, 3> CaseFile::vector3_in(const std::string& key, const Bounds& bounds) {
  const std::vector<double> v = read_numbers(key, 3, 3, fmt::format("an array of three numbers, each {}", bounds.text), bounds);
  record(key, canonical(v), std::nullopt);
  return {v[0], v[1], v[2]};
}

std::array<double, 3> CaseFile::vector3_or(const std::string& key, const std::array<double, 3>& fallback) {
  const Bounds bounds = registered_bounds(key, KeyKind::vector3);
  read_.insert(key);
  if (find(key) == nullptr) {
    const std::vector<double> v(fallback.begin(), fallback.end());
    record(key, canonical(v), canonical(v));
    return fallback;
  }
  const std::array<double, 3> v = vector3_in(key, bounds);
  defaults_[key] = canonical(std::vector<double>(fallback.begin(), fallback.end()));
  return v;
}

std::vector<double> CaseFile::numbers_or(const std::string& key, const std::vector<double>& fallback) {
  return numbers_in(key, fallback, registered_bounds(key, KeyKind::numbers));
}

std::vector<double> CaseFile::numbers_or(const std::string& key, const std::vector<double>& fallback, const Bounds& bounds) {
  refuse_explicit(key);
  return numbers_in(key, fallback, bounds);
}

std::vector<double> CaseFile::numbers_in(const std::string& key, const std::vector<double>& fallback,
                                         const Bounds& bounds) {
  read_.insert(key);
  std::vector<double> v = fallback;
  if (find(key) != nullptr) {
    v = read_numbers(key, 1, std::numeric_limits<std::size_t>::max(),
                     fmt::format("a non-empty array of numbers, each {}", bounds.text), bounds);
  }
  record(key, canonical(v), canonical(fallback));
  return v;
}

void CaseFile::collect_unknown(const toml::table& table, const std::string& prefix,
                               std::vector<std::string>& out) const {
  for (const auto& [k, node] : table) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table()) {
      collect_unknown(*sub, key, out);
    } else if (read_.count(key) == 0 && std::find(out.begin(), out.end(), key) == out.end()) {
      out.push_back(key);
    }
  }
}

void CaseFile::reject_unknown_keys() const {
  std::vector<std::string> unknown;
  for (auto layer = layers_.rbegin(); layer != layers_.rend(); ++layer) collect_unknown(layer->table, "", unknown);
  if (unknown.empty()) return;
  const std::string& key = unknown.front();
  const std::size_t dot = key.rfind('.');
  const std::string section = dot == std::string::npos ? "" : key.substr(0, dot);
  std::vector<std::string> known;
  for (const std::string& r : read_) {
    if (section.empty() ? r.find('.') == std::string::npos
                        : (r.rfind(section + ".", 0) == 0 && r.find('.', section.size() + 1) == std::string::npos)) {
      known.push_back(r.substr(section.empty() ? 0 : section.size() + 1));
    }
  }
  std::string message = fmt::format("{}: unknown key '{}'", where(key), key);
  if (!known.empty()) {
    message += fmt::format(" (expected one of: {})", fmt::join(known, ", "));
  }
  if (unknown.size() > 1) message += fmt::format("; {} more unknown key(s) follow it", unknown.size() - 1);
  throw CaseError(message);
}

}  // namespace evtol::app
