#pragma once
// Reading JSON sections whose fields are all required (private): the fields are the keys that
// to_json writes for a default-constructed struct, so the struct's one field list (nlohmann's
// type macros) also says what a file must hold.

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "covnav/core/error.h"

namespace covnav::prediction::detail {

/// Throws covnav::Error "<where>: missing field 'k'" or "<where>: field 'k' has the wrong type
/// (...)" for the first key of `defaults` (an object) that `j` lacks or holds as another JSON
/// type (any number matches a number), except the keys in `optional`.
inline void checkFields(const nlohmann::json& j, const nlohmann::json& defaults,
                        const std::string& where,
                        std::initializer_list<const char*> optional = {}) {
  for (const auto& [name, value] : defaults.items()) {
    bool is_optional = false;
    for (const char* o : optional) is_optional = is_optional || name == o;
    if (!j.is_object() || !j.contains(name)) {
      if (is_optional) continue;
      throw Error(where + ": missing field '" + name + "'");
    }
    const auto& v = j.at(name);
    const bool same_kind = value.is_number() ? v.is_number() : v.type() == value.type();
    if (!same_kind) {
      throw Error(where + ": field '" + name + "' has the wrong type (" + v.type_name() + ")");
    }
  }
}

/// Reads section `key` of `j` as a T whose every field is required (checkFields against a
/// default T); a missing section counts as empty.
template <typename T>
T requiredSection(const nlohmann::json& j, const char* key, const std::string& where) {
  const nlohmann::json none = nlohmann::json::object();
  const nlohmann::json& s =
      j.is_object() && j.contains(key) && j.at(key).is_object() ? j.at(key) : none;
  checkFields(s, nlohmann::json(T{}), where + ": " + key);
  return s.get<T>();
}

}  // namespace covnav::prediction::detail
