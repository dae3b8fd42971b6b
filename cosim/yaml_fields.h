#pragma once
/// @file
/// Reading and writing scenario sections field by field, with every key validated: the
/// runtime's own sections and each vehicle's section use the same reader, so every error
/// names the file, the key path and the fix in the same words.
///
/// A section is a struct with a `visitFields(V& v, S& s)` found by argument-dependent lookup
/// (declared in the struct's namespace) that lists its fields once:
///   v.field("m1", s.m1, Check::positive());  v.section("limits", s.limits);  v.list("moves", s.moves);
/// FieldReader fills the struct from YAML (keeping defaults for absent keys, rejecting unknown
/// keys); FieldWriter writes it back in the same order.

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "cosim/number_text.h"

namespace aerocosim {

/// Bad scenario input; the message names the file, the key and the fix.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Allowed values of a field.
struct Check {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< value must be > lo (not >=)
  std::vector<std::string> choices;

  static Check positive() {
    Check c;
    c.lo = 0.0;
    c.lo_open = true;
    return c;
  }
  static Check nonNegative() {
    Check c;
    c.lo = 0.0;
    return c;
  }
  static Check range(double lo, double hi) {
    Check c;
    c.lo = lo;
    c.hi = hi;
    return c;
  }
  static Check oneOf(std::vector<std::string> v) {
    Check c;
    c.choices = std::move(v);
    return c;
  }
};

std::string joinWords(const std::vector<std::string>& v);

/// A value type with its own text form (an enum such as a PVTOL case): specialise
/// `TextValue<T>` with `static bool parse(const std::string&, T&)`, `static std::string
/// print(T)` and `static const char* allowed()`.
template <typename T>
struct TextValue;

/// Reads fields from a YAML map, validating each and rejecting keys nobody asked for.
class FieldReader {
 public:
  FieldReader(YAML::Node node, std::string path, std::string origin)
      : node_(std::move(node)), path_(std::move(path)), origin_(std::move(origin)) {
    if (node_ && !node_.IsNull() && !node_.IsMap())
      fail(path_.empty() ? "top level" : path_, "must be a mapping of keys");
  }

  template <typename T>
  void field(const char* key, T& value, const Check& check = {}) {
    known_.push_back(key);
    peek(key, value, check);
  }

  /// Reads a field ahead of the full visit (a key that decides the others' defaults, such as
  /// a PVTOL case), with the same checks and error path; the visit reads it again as usual.
  template <typename T>
  void peek(const char* key, T& value, const Check& check = {}) const {
    const YAML::Node v = node_ ? node_[key] : YAML::Node();
    if (!v || v.IsNull()) return;  // keep the default
    read(v, keyPath(key), value, check);
  }

  /// A field the resolved text leaves out while it holds `unwritten` (a key added after logs of
  /// scenarios without it were made: their resolved text, and so their runs, stay the same).
  template <typename T>
  void fieldUnless(const char* key, T& value, const T& unwritten, const Check& check = {}) {
    (void)unwritten;
    field(key, value, check);
  }
  /// The same for a section, left out while `written` is false.
  template <typename S>
  void sectionIf(bool written, const char* key, S& s) {
    (void)written;
    section(key, s);
  }

  template <typename S>
  void section(const char* key, S& s) {
    known_.push_back(key);
    FieldReader sub(node_ ? node_[key] : YAML::Node(), keyPath(key), origin_);
    visitFields(sub, s);
    sub.finish();
  }

  template <typename S>
  void list(const char* key, std::vector<S>& items) {
    known_.push_back(key);
    const YAML::Node v = node_ ? node_[key] : YAML::Node();
    if (!v || v.IsNull()) return;
    if (!v.IsSequence()) fail(keyPath(key), "must be a list");
    items.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      S item;
      FieldReader sub(v[i], keyPath(key) + "[" + std::to_string(i) + "]", origin_);
      visitFields(sub, item);
      sub.finish();
      items.push_back(item);
    }
  }

  /// Marks a key as read by someone else (a sub-reader of the same node).
  void known(const char* key) { known_.push_back(key); }
  /// A sub-reader of a key's node (for a section whose reader is chosen at run time).
  FieldReader child(const char* key) const {
    return FieldReader(node_ ? node_[key] : YAML::Node(), keyPath(key), origin_);
  }
  const YAML::Node& node() const { return node_; }
  const std::string& origin() const { return origin_; }

  /// Fails on any key of this map nobody asked for, and on a key given twice (YAML would
  /// silently keep the first).
  void finish() const {
    if (!node_ || !node_.IsMap()) return;
    std::vector<std::string> seen;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      const std::string line = " (line " + std::to_string(kv.first.Mark().line + 1) + ")";
      for (const auto& s : seen)
        if (s == k) fail(keyPath(k) + line, "given twice; keep one");
      seen.push_back(k);
      bool found = false;
      for (const auto& n : known_) found = found || n == k;
      if (!found) fail(keyPath(k) + line, "unknown key; known keys here: " + joinWords(known_));
    }
  }

  /// Throws ScenarioError "<origin>: <path.key>: <what>".
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ScenarioError(origin_ + ": " + key + ": " + what);
  }
  /// The same with the key relative to this section.
  [[noreturn]] void failAt(const std::string& key, const std::string& what) const { fail(keyPath(key), what); }
  std::string keyPath(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

 private:
  void checkNumber(const std::string& key, double x, const Check& c) const {
    if (!std::isfinite(x)) fail(key, "must be a finite number");
    const bool below = c.lo_open ? !(x > c.lo) : x < c.lo;
    if (below || x > c.hi) {
      std::ostringstream msg;
      msg << "value " << x << " is out of range; it must be " << (c.lo_open ? "> " : ">= ") << c.lo;
      if (c.hi < std::numeric_limits<double>::infinity()) msg << " and <= " << c.hi;
      fail(key, msg.str());
    }
  }
  template <typename T>
  T scalar(const YAML::Node& v, const std::string& key, const char* what) const {
    if (!v.IsScalar()) fail(key, std::string("must be ") + what);
    try {
      return v.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "'" + v.Scalar() + "' is not " + what);
    }
  }
  void read(const YAML::Node& v, const std::string& key, double& out, const Check& c) const {
    out = scalar<double>(v, key, "a number");
    checkNumber(key, out, c);
  }
  void read(const YAML::Node& v, const std::string& key, int64_t& out, const Check& c) const {
    out = scalar<int64_t>(v, key, "an integer");
    checkNumber(key, static_cast<double>(out), c);
  }
  void read(const YAML::Node& v, const std::string& key, uint64_t& out, const Check&) const {
    if (v.IsScalar() && !v.Scalar().empty() && v.Scalar()[0] == '-') fail(key, "must be a non-negative integer");
    out = scalar<uint64_t>(v, key, "a non-negative integer");
  }
  void read(const YAML::Node& v, const std::string& key, bool& out, const Check&) const {
    out = scalar<bool>(v, key, "true or false");
  }
  void read(const YAML::Node& v, const std::string& key, std::string& out, const Check& c) const {
    out = scalar<std::string>(v, key, "a string");
    if (!c.choices.empty()) {
      bool ok = false;
      for (const auto& ch : c.choices) ok = ok || ch == out;
      if (!ok) fail(key, "'" + out + "' is not allowed; use one of: " + joinWords(c.choices));
    }
  }
  template <typename T, typename = decltype(TextValue<T>::allowed())>
  void read(const YAML::Node& v, const std::string& key, T& out, const Check&) const {
    const std::string s = scalar<std::string>(v, key, "a name");
    if (!TextValue<T>::parse(s, out)) fail(key, "'" + s + "' is not allowed; use one of: " + TextValue<T>::allowed());
  }
  template <int N>
  void read(const YAML::Node& v, const std::string& key, Eigen::Matrix<double, N, 1>& out, const Check& c) const {
    if (!v.IsSequence() || v.size() != static_cast<std::size_t>(N)) {
      std::string example;
      for (int i = 0; i < N; ++i) example += (i ? ", " : "") + std::string(i == 0 ? "0" : "0.1");
      fail(key, "must be a list of " + std::to_string(N) + " numbers, e.g. [" + example + "]");
    }
    for (int i = 0; i < N; ++i) read(v[i], key + "[" + std::to_string(i) + "]", out[i], c);
  }

  YAML::Node node_;
  std::string path_;
  std::string origin_;
  std::vector<std::string> known_;
};

/// Writes the same fields back, in the same order.
class FieldWriter {
 public:
  /// every_key: also the fields and sections a resolved text leaves out at their defaults
  /// (fieldUnless, sectionIf), so that `--set` finds every key.
  explicit FieldWriter(YAML::Emitter& out, bool every_key = false) : out_(out), every_key_(every_key) {}
  template <typename T>
  void field(const char* key, const T& value, const Check& = {}) {
    out_ << YAML::Key << key << YAML::Value;
    write(value);
  }
  template <typename T>
  void fieldUnless(const char* key, const T& value, const T& unwritten, const Check& check = {}) {
    if (every_key_ || !(value == unwritten)) field(key, value, check);
  }
  template <typename S>
  void sectionIf(bool written, const char* key, S& s) {
    if (every_key_ || written) section(key, s);
  }
  template <typename S>
  void section(const char* key, S& s) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    visitFields(*this, s);
    out_ << YAML::EndMap;
  }
  template <typename S>
  void list(const char* key, std::vector<S>& items) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (auto& item : items) {
      out_ << YAML::BeginMap;
      visitFields(*this, item);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void known(const char*) {}
  YAML::Emitter& emitter() { return out_; }

 private:
  void write(double x) { writeNumber(x); }
  /// Shortest round-trip text (0.05, not 0.050000000000000003); YAML's own .inf / .nan otherwise.
  void writeNumber(double x) {
    if (std::isfinite(x))
      out_ << shortestNumber(x);
    else
      out_ << x;
  }
  void write(int64_t x) { out_ << x; }
  void write(uint64_t x) { out_ << x; }
  void write(bool x) { out_ << x; }
  void write(const std::string& x) { out_ << x; }
  template <typename T, typename = decltype(TextValue<T>::allowed())>
  void write(const T& x) {
    out_ << TextValue<T>::print(x);
  }
  template <int N>
  void write(const Eigen::Matrix<double, N, 1>& v) {
    out_ << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < N; ++i) writeNumber(v[i]);
    out_ << YAML::EndSeq;
  }
  YAML::Emitter& out_;
  bool every_key_ = false;
};

}  // namespace aerocosim
