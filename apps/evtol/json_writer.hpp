#pragma once
// A small streaming JSON writer for the app's summaries: objects, arrays, strings, numbers
// (shortest round-trip form; NaN and infinities become null, which JSON has no number for).
#include <string>
#include <string_view>
#include <vector>

namespace evtol::app {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double x);
  JsonWriter& value(long long x);
  JsonWriter& value(int x) { return value(static_cast<long long>(x)); }
  JsonWriter& value(bool b);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& null();
  JsonWriter& array(const std::vector<double>& xs);

  /// The document; throws std::logic_error if an object or array is still open.
  [[nodiscard]] std::string str() const;

 private:
  void before_value();
  void newline();
  void write_string(std::string_view s);
  JsonWriter& close(char bracket);

  std::string out_;
  std::vector<bool> first_;  // one entry per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace evtol::app
