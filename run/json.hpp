#pragma once
// A small JSON writer for summaries and exports: fields in the order written,
// doubles with 17 significant digits so values round-trip.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace terrace {

std::string jsonEscape(const std::string& s);
// Text for XML or HTML (JUnit files, reports): & < > " ' as entities, control
// characters XML 1.0 forbids as '?'.
std::string xmlEscape(const std::string& s);
std::string jsonNumber(double v);  // null for NaN/inf

class JsonWriter {
 public:
  void begin() { open('{'); }
  void end() { close('}'); }
  void beginArray() { open('['); }
  void endArray() { close(']'); }
  void key(const std::string& k) {
    comma();
    out_ += jsonEscape(k) + ":";
    after_key_ = true;
  }
  void value(const std::string& v) { raw(jsonEscape(v)); }
  void value(const char* v) { raw(jsonEscape(v)); }
  void value(double v) { raw(jsonNumber(v)); }
  void value(bool v) { raw(v ? "true" : "false"); }
  void value(std::uint64_t v) { raw(std::to_string(v)); }
  void value(std::int64_t v) { raw(std::to_string(v)); }
  void raw(const std::string& text) {
    comma();
    out_ += text;
  }
  template <class T>
  void field(const std::string& k, const T& v) {
    key(k);
    value(v);
  }
  void array(std::initializer_list<double> v) {
    beginArray();
    for (double x : v) value(x);
    endArray();
  }
  const std::string& str() const { return out_; }

 private:
  void comma() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (!first_.empty() && !first_.back()) out_ += ",";
    if (!first_.empty()) first_.back() = false;
  }
  void open(char c) {
    comma();
    out_ += c;
    first_.push_back(true);
  }
  void close(char c) {
    out_ += c;
    first_.pop_back();
  }
  std::string out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

// A parsed JSON document (campaign results are read back with this).
struct JsonValue {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0.0;
  std::string text;  // a string's value, or a number as written
  std::vector<JsonValue> items;     // an array's elements; an object's values
  std::vector<std::string> keys;    // an object's keys, in document order, beside items

  const JsonValue* get(const std::string& key) const;
  std::string str(const std::string& key, const std::string& def = "") const;
  double num(const std::string& key, double def = 0.0) const;
  bool flag(const std::string& key, bool def = false) const;
};

// Strict RFC 8259 parse of a whole document; nullopt (and `error`) on anything else.
std::optional<JsonValue> parseJson(const std::string& text, std::string* error = nullptr);

}  // namespace terrace
