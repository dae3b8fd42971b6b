#include "cosim/lcm_type_catalog.h"

#include <cctype>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace aerocosim {
namespace {

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

/// Bytes one element of a primitive takes; 0 for a string or a struct (variable).
std::size_t primitiveBytes(const std::string& type) {
  if (type == "int8_t" || type == "boolean" || type == "byte") return 1;
  if (type == "int16_t") return 2;
  if (type == "int32_t" || type == "float") return 4;
  if (type == "int64_t" || type == "double") return 8;
  return 0;
}
bool isPrimitive(const std::string& type) { return primitiveBytes(type) > 0 || type == "string"; }

/// One .lcm file: `package`, comments, one `struct NAME { TYPE NAME[DIM]...; ... }`.
LcmType parseType(const LcmTypeSource& src) {
  LcmType t;
  t.name = src.name;
  t.hash = src.hash;
  std::istringstream in(src.text);
  std::string line, pending_comment;
  bool in_struct = false, done = false;
  auto fail = [&](const std::string& why) {
    throw std::logic_error(src.name + ".lcm: " + why + " (line \"" + trimmed(line) + "\")");
  };
  while (std::getline(in, line)) {
    std::string code = line, comment;
    if (const auto c = line.find("//"); c != std::string::npos) {
      code = line.substr(0, c);
      comment = trimmed(line.substr(c + 2));
    }
    code = trimmed(code);
    if (code.empty()) {
      if (comment.empty()) continue;
      if (!in_struct) {
        t.comment += (t.comment.empty() ? "" : " ") + comment;
      } else if (!t.fields.empty() && pending_comment.empty()) {
        t.fields.back().comment += " " + comment;  // a field's comment that goes on
      }
      continue;
    }
    if (code.rfind("package", 0) == 0) continue;
    if (code.rfind("struct", 0) == 0) {
      in_struct = true;
      continue;
    }
    if (code == "{") continue;
    if (code == "}") {
      done = true;
      break;
    }
    if (!in_struct) fail("text before the struct");
    if (code.rfind("const ", 0) == 0) continue;  // constants are not encoded
    if (code.back() != ';') fail("a member must end with ';'");
    code.pop_back();
    std::istringstream decl(code);
    std::string type, rest;
    decl >> type;
    std::getline(decl, rest);
    if (const auto dot = type.rfind('.'); dot != std::string::npos) type = type.substr(dot + 1);  // aerocosim.header_t
    std::istringstream names(rest);
    std::string one;
    while (std::getline(names, one, ',')) {
      one = trimmed(one);
      LcmField f;
      f.type = type;
      f.comment = comment;
      const auto bracket = one.find('[');
      f.name = trimmed(one.substr(0, bracket));
      for (auto b = bracket; b != std::string::npos; b = one.find('[', b + 1)) {
        const auto e = one.find(']', b);
        if (e == std::string::npos) fail("an unclosed [");
        f.dims.push_back(trimmed(one.substr(b + 1, e - b - 1)));
      }
      if (f.name.empty()) fail("a member without a name");
      t.fields.push_back(f);
    }
  }
  if (!done) throw std::logic_error(src.name + ".lcm: no closing '}'");
  return t;
}

/// The bytes of a message, read front to back, never past the end.
class Cursor {
 public:
  Cursor(const uint8_t* p, std::size_t n) : p_(p), n_(n) {}
  bool has(std::size_t bytes) const { return bytes <= n_ - at_; }
  std::size_t left() const { return n_ - at_; }
  uint64_t bigEndian(std::size_t bytes) {
    uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v = (v << 8) | p_[at_ + i];
    at_ += bytes;
    return v;
  }
  const char* take(std::size_t bytes) {
    const char* s = reinterpret_cast<const char*>(p_ + at_);
    at_ += bytes;
    return s;
  }

 private:
  const uint8_t* p_;
  std::size_t n_, at_ = 0;
};

}  // namespace

std::string LcmField::unit() const {
  const auto b = comment.find('[');
  const auto e = comment.find(']', b);
  if (b == std::string::npos || e == std::string::npos) return "";
  return trimmed(comment.substr(b + 1, e - b - 1));
}

const LcmTypeCatalog& LcmTypeCatalog::aerocosim() {
  static const LcmTypeCatalog catalog(lcmTypeSources());
  return catalog;
}

LcmTypeCatalog::LcmTypeCatalog(const std::vector<LcmTypeSource>& sources) {
  for (const auto& s : sources) by_name_.emplace(s.name, parseType(s));
  for (const auto& [name, t] : by_name_) {
    by_hash_.emplace(t.hash, &t);
    for (const auto& f : t.fields)
      if (!isPrimitive(f.type) && !by_name_.count(f.type))
        throw std::logic_error(name + ".lcm: field " + f.name + " of unknown type " + f.type);
  }
}

const LcmType* LcmTypeCatalog::byHash(int64_t hash) const {
  const auto it = by_hash_.find(hash);
  return it == by_hash_.end() ? nullptr : it->second;
}

const LcmType* LcmTypeCatalog::byName(const std::string& name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &it->second;
}

const LcmType* LcmTypeCatalog::typeOf(const void* data, std::size_t size) const {
  if (size < 8) return nullptr;
  Cursor c(static_cast<const uint8_t*>(data), size);
  return byHash(static_cast<int64_t>(c.bigEndian(8)));
}

namespace {

/// Decodes one struct's fields (its fingerprint already read) into `out`; false on bytes that
/// do not hold them.
bool decodeStruct(const LcmTypeCatalog& catalog, const LcmType& type, Cursor& c, nlohmann::json& out, int depth);

bool decodeElement(const LcmTypeCatalog& catalog, const std::string& type, Cursor& c, nlohmann::json& out, int depth) {
  if (type == "string") {
    if (!c.has(4)) return false;
    const auto n = static_cast<int32_t>(c.bigEndian(4));
    if (n < 1 || !c.has(static_cast<std::size_t>(n))) return false;
    const char* s = c.take(static_cast<std::size_t>(n));
    if (s[n - 1] != '\0') return false;
    out = std::string(s, static_cast<std::size_t>(n - 1));
    return true;
  }
  const std::size_t bytes = primitiveBytes(type);
  if (bytes == 0) {
    const LcmType* nested = catalog.byName(type);
    out = nlohmann::json::object();
    return nested && decodeStruct(catalog, *nested, c, out, depth + 1);
  }
  if (!c.has(bytes)) return false;
  const uint64_t raw = c.bigEndian(bytes);
  if (type == "double") {
    double d;
    std::memcpy(&d, &raw, 8);
    out = d;
  } else if (type == "float") {
    const auto r32 = static_cast<uint32_t>(raw);
    float f;
    std::memcpy(&f, &r32, 4);
    out = f;
  } else if (type == "boolean") {
    out = raw != 0;
  } else if (type == "byte") {
    out = static_cast<uint8_t>(raw);
  } else {  // a signed integer: sign-extend from its width
    const int shift = static_cast<int>(64 - 8 * bytes);
    out = static_cast<int64_t>(raw << shift) >> shift;
  }
  return true;
}

bool decodeArray(const LcmTypeCatalog& catalog, const LcmField& f, const std::vector<int64_t>& sizes, std::size_t dim,
                 Cursor& c, nlohmann::json& out, int depth) {
  if (dim == sizes.size()) return decodeElement(catalog, f.type, c, out, depth);
  const int64_t n = sizes[dim];
  // Every element takes at least a byte: a count the bytes cannot hold is refused before any work.
  if (n < 0 || static_cast<uint64_t>(n) > c.left()) return false;
  out = nlohmann::json::array();
  for (int64_t i = 0; i < n; ++i) {
    nlohmann::json e;
    if (!decodeArray(catalog, f, sizes, dim + 1, c, e, depth)) return false;
    out.push_back(std::move(e));
  }
  return true;
}

bool decodeStruct(const LcmTypeCatalog& catalog, const LcmType& type, Cursor& c, nlohmann::json& out, int depth) {
  if (depth > 8) return false;  // our types nest one deep; a loop in a definition ends here
  for (const auto& f : type.fields) {
    std::vector<int64_t> sizes;
    for (const auto& d : f.dims) {
      if (!d.empty() && std::isdigit(static_cast<unsigned char>(d[0]))) {
        sizes.push_back(std::stoll(d));
      } else {
        const auto it = out.find(d);
        if (it == out.end() || !it->is_number_integer()) return false;
        sizes.push_back(it->get<int64_t>());
      }
    }
    nlohmann::json value;
    if (!decodeArray(catalog, f, sizes, 0, c, value, depth)) return false;
    out[f.name] = std::move(value);
  }
  return true;
}

nlohmann::json elementSchema(const LcmTypeCatalog& catalog, const std::string& type, int depth);

nlohmann::json structSchema(const LcmTypeCatalog& catalog, const LcmType& t, int depth) {
  nlohmann::json s = {{"type", "object"}, {"title", t.name}};
  if (!t.comment.empty()) s["description"] = t.comment;
  s["properties"] = nlohmann::json::object();
  for (const auto& f : t.fields) {
    nlohmann::json p = elementSchema(catalog, f.type, depth);
    for (std::size_t d = 0; d < f.dims.size(); ++d) p = {{"type", "array"}, {"items", p}};
    if (!f.comment.empty()) p["description"] = f.comment;
    s["properties"][f.name] = p;
  }
  return s;
}

nlohmann::json elementSchema(const LcmTypeCatalog& catalog, const std::string& type, int depth) {
  if (type == "string") return {{"type", "string"}};
  if (type == "boolean") return {{"type", "boolean"}};
  if (type == "double" || type == "float") return {{"type", "number"}};
  if (primitiveBytes(type) > 0) return {{"type", "integer"}};
  const LcmType* nested = catalog.byName(type);
  if (!nested || depth > 8) return nlohmann::json::object();
  return structSchema(catalog, *nested, depth + 1);
}

}  // namespace

std::optional<nlohmann::json> LcmTypeCatalog::toJson(const LcmType& type, const void* data, std::size_t size) const {
  Cursor c(static_cast<const uint8_t*>(data), size);
  if (!c.has(8) || static_cast<int64_t>(c.bigEndian(8)) != type.hash) return std::nullopt;
  nlohmann::json out = nlohmann::json::object();
  if (!decodeStruct(*this, type, c, out, 0) || c.left() != 0) return std::nullopt;
  return out;
}

nlohmann::json LcmTypeCatalog::jsonSchema(const LcmType& type) const {
  nlohmann::json s = structSchema(*this, type, 0);
  s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  return s;
}

}  // namespace aerocosim
