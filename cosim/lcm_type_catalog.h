#pragma once
/// @file
/// The aerocosim message types read from their .lcm definitions (cosim/lcm_type_sources.h):
/// each field's name, type, array sizes and comment, so a tool can turn any encoded message
/// into JSON with named fields and describe it by a JSON Schema (MCAP export) without code
/// per type. The decode follows LCM's encoding (big-endian; an 8-byte fingerprint, then the
/// fields in order; a nested struct without its fingerprint; a string as an int32 length that
/// counts its terminating NUL) and trusts no count: a message the bytes cannot hold is refused.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cosim/lcm_type_sources.h"

namespace aerocosim {

struct LcmField {
  std::string name;
  std::string type;               ///< a primitive (int8_t ... double, string, boolean, byte) or a struct's name
  std::vector<std::string> dims;  ///< array sizes, outermost first: a number, or an earlier integer field's name
  std::string comment;            ///< the `//` comment on its line, "" if none
  /// The unit the comment gives in brackets ("[m]" -> "m"), "" if none.
  std::string unit() const;
};

struct LcmType {
  std::string name;
  int64_t hash = 0;
  std::string comment;  ///< the comment lines before `struct`
  std::vector<LcmField> fields;
};

class LcmTypeCatalog {
 public:
  /// The aerocosim types. Throws std::logic_error if a .lcm text cannot be parsed (a build error).
  static const LcmTypeCatalog& aerocosim();
  explicit LcmTypeCatalog(const std::vector<LcmTypeSource>& sources);

  const LcmType* byHash(int64_t hash) const;
  const LcmType* byName(const std::string& name) const;
  /// The type whose fingerprint leads `data`, nullptr for a message of no type known here.
  const LcmType* typeOf(const void* data, std::size_t size) const;

  /// The message as JSON: an object of its fields, arrays as JSON arrays, nested structs as
  /// objects, int64 as numbers (exact below 2^53). nullopt if the bytes are not one whole
  /// message of `type` (another fingerprint, a count past the end, bytes left over).
  std::optional<nlohmann::json> toJson(const LcmType& type, const void* data, std::size_t size) const;
  /// A JSON Schema (draft 2020-12) of what toJson gives: each field's type and, as its
  /// description, its comment.
  nlohmann::json jsonSchema(const LcmType& type) const;

 private:
  std::map<std::string, LcmType> by_name_;
  std::map<int64_t, const LcmType*> by_hash_;
};

}  // namespace aerocosim
