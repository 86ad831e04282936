// evtol_json_check FILE CHECK...: the tests' reader of the app's JSON files (summary.json,
// propcal.json, mesh_report.json). Each CHECK is
//   PATH<=BOUND   |value| <= BOUND (a change, an error: its size, whatever its sign)
//   PATH>=BOUND   value >= BOUND
//   PATH==VALUE   VALUE is null, true, false, a number, or else a string ("..." quotes one
//                 that would read as one of those)
// with PATH a '/'-separated list of object keys and array indices, e.g.
// interfaces/0/closure_error_child_side/area<=1e-12. A check that fails names the file, the path
// and what it found. Exit code 0 when every check passes, 1 when one fails (or the file cannot be
// read as JSON, or a check is malformed), 2 without a file and a check.
//
// evtol_json_check --agree PATH TOL FILE FILE...: the numbers at PATH in the files agree within
// the relative tolerance TOL, (max - min) <= TOL max |value| (runs of one case at several
// settings that should give the same figure); the values are printed, and a failure names them.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace {

using nlohmann::ordered_json;

struct Failure {
  std::string message;
};

struct Check {
  std::string path, op, expected;
};

// The first operator splits the check: a string to compare with may hold one too.
Check parse_check(std::string_view text) {
  std::size_t at = std::string_view::npos;
  for (const std::string_view op : {"<=", ">=", "=="}) at = std::min(at, text.find(op));
  if (at == 0 || at == std::string_view::npos) {
    throw Failure{"bad check '" + std::string(text) + "': expected PATH<=BOUND, PATH>=BOUND or PATH==VALUE"};
  }
  return {std::string(text.substr(0, at)), std::string(text.substr(at, 2)), std::string(text.substr(at + 2))};
}

// The whole text as a number, or none (from_chars: no locale, no leading space or '+').
std::optional<double> number(std::string_view text) {
  double x = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return x;
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> keys;
  std::size_t begin = 0;
  for (std::size_t slash; (slash = path.find('/', begin)) != std::string::npos; begin = slash + 1) {
    keys.push_back(path.substr(begin, slash - begin));
  }
  keys.push_back(path.substr(begin));
  return keys;
}

// Where in the document a path's first keys lead, for a message.
std::string where(const std::string& walked) { return walked.empty() ? "the top" : "'" + walked + "'"; }

// The value at the path; a missing key, an index past the end or a step into a number fails,
// naming the part of the path that was there.
const ordered_json& find(const ordered_json& doc, const std::string& path) {
  const ordered_json* at = &doc;
  std::string walked;
  for (const std::string& key : split_path(path)) {
    if (at->is_object()) {
      const auto it = at->find(key);
      if (it == at->end()) throw Failure{"no key '" + key + "' in the object at " + where(walked)};
      at = &*it;
    } else if (at->is_array()) {
      const std::optional<double> i = number(key);
      if (!i || *i < 0 || *i != std::floor(*i) || *i >= static_cast<double>(at->size())) {
        throw Failure{"no index '" + key + "' in the array of " + std::to_string(at->size()) + " at " + where(walked)};
      }
      at = &(*at)[static_cast<std::size_t>(*i)];
    } else {
      throw Failure{"'" + walked + "' is " + at->dump() + ", not an object or array to find '" + key + "' in"};
    }
    walked += (walked.empty() ? "" : "/") + key;
  }
  return *at;
}

// What == compares with: the expected text read as JSON's null, true, false or a number, or
// else as a string.
ordered_json expected_value(const std::string& text) {
  if (text == "null") return nullptr;
  if (text == "true") return true;
  if (text == "false") return false;
  if (const std::optional<double> x = number(text)) return *x;
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') return text.substr(1, text.size() - 2);
  return text;
}

bool same(const ordered_json& found, const ordered_json& expected) {
  if (expected.is_number()) return found.is_number() && found.get<double>() == expected.get<double>();
  return found == expected;
}

// Returns what passed, for the log; throws Failure with what did not.
std::string run_check(const ordered_json& doc, const Check& c) {
  const ordered_json& found = find(doc, c.path);
  const std::string shown = c.path + " = " + found.dump();
  if (c.op == "==") {
    if (!same(found, expected_value(c.expected)))
      throw Failure{shown + ", expected " + expected_value(c.expected).dump()};
    return shown;
  }
  const std::optional<double> bound = number(c.expected);
  if (!bound) throw Failure{"bad bound '" + c.expected + "' in '" + c.path + c.op + c.expected + "'"};
  if (!found.is_number()) throw Failure{shown + ", expected a number"};
  const double x = found.get<double>();
  if (c.op == "<=" && !(std::abs(x) <= *bound)) throw Failure{shown + ", expected |value| <= " + c.expected};
  if (c.op == ">=" && !(x >= *bound)) throw Failure{shown + ", expected >= " + c.expected};
  return shown + " (" + c.op + " " + c.expected + ")";
}

ordered_json read(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Failure{"cannot be read"};
  try {
    return ordered_json::parse(in);
  } catch (const ordered_json::parse_error& e) {
    throw Failure{std::string("is not JSON: ") + e.what()};
  }
}

}  // namespace

// --agree PATH TOL FILE...: 0 when the values agree, 1 when not (or one cannot be read).
int agree(const std::string& path, const std::string& tolerance, const std::vector<std::string>& files) {
  const std::optional<double> tol = number(tolerance);
  if (!tol || !(*tol >= 0.0)) {
    std::fprintf(stderr, "--agree: bad tolerance '%s'\n", tolerance.c_str());
    return 1;
  }
  std::vector<double> values;
  std::string shown;
  for (const std::string& file : files) {
    try {
      const ordered_json doc = read(file);
      const ordered_json& found = find(doc, path);
      if (!found.is_number()) throw Failure{path + " = " + found.dump() + ", expected a number"};
      values.push_back(found.get<double>());
      shown += "  " + file + ": " + path + " = " + found.dump() + "\n";
    } catch (const Failure& f) {
      std::fprintf(stderr, "%s: %s\n", file.c_str(), f.message.c_str());
      return 1;
    }
  }
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double scale = std::max(std::abs(*lo), std::abs(*hi));
  const double spread = scale > 0.0 ? (*hi - *lo) / scale : 0.0;
  std::printf("%s", shown.c_str());
  if (!(spread <= *tol)) {
    std::fprintf(stderr, "%s differs by %g of its largest value, expected at most %s\n", path.c_str(), spread,
                 tolerance.c_str());
    return 1;
  }
  std::printf("%s agrees within %g (<= %s)\n", path.c_str(), spread, tolerance.c_str());
  return 0;
}

int main(int argc, char** argv) {
  if (argc >= 2 && std::string_view(argv[1]) == "--agree") {
    if (argc < 6) {
      std::fputs("usage: evtol_json_check --agree PATH TOL FILE FILE...\n", stderr);
      return 2;
    }
    return agree(argv[2], argv[3], std::vector<std::string>(argv + 4, argv + argc));
  }
  if (argc < 3) {
    std::fputs("usage: evtol_json_check FILE PATH<=BOUND|PATH>=BOUND|PATH==VALUE...\n", stderr);
    return 2;
  }
  const std::string file = argv[1];
  ordered_json doc;
  try {
    doc = read(file);
  } catch (const Failure& f) {
    std::fprintf(stderr, "%s: %s\n", file.c_str(), f.message.c_str());
    return 1;
  }
  int failed = 0;
  for (int a = 2; a < argc; ++a) {
    try {
      std::printf("%s\n", run_check(doc, parse_check(argv[a])).c_str());
    } catch (const Failure& f) {
      std::fprintf(stderr, "%s: %s: %s\n", file.c_str(), argv[a], f.message.c_str());
      ++failed;
    }
  }
  return failed == 0 ? 0 : 1;
}
