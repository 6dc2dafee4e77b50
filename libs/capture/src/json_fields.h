#pragma once
// Small helpers for validating JSON documents with errors that name the file and the dotted field.
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "ira/core/error.h"

namespace ira::capture::detail {

using Json = nlohmann::json;

// Parses `text`, read from `file`; a syntax error names the file.
inline Expected<Json> parseJson(const std::string& text, const std::filesystem::path& file) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    return Error::invalidInput(std::string("JSON syntax error: ") + e.what()).inFile(file);
  }
}

struct Fields {
  std::filesystem::path file;

  Error bad(const std::string& field, const std::string& what) const {
    return Error::invalidInput(what).inFile(file).atField(field);
  }
  static std::string typeName(const Json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number (" + v.dump() + ")";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
  }
  static std::string key(const std::string& parent, std::string_view name) {
    return parent.empty() ? std::string(name) : parent + "." + std::string(name);
  }
  static std::string index(const std::string& parent, std::size_t i) {
    return parent + "[" + std::to_string(i) + "]";
  }
  Status checkKeys(const Json& object, const std::string& field,
                   std::initializer_list<std::string_view> allowed) const {
    if (!object.is_object()) return bad(field, "expected an object, got " + typeName(object));
    for (const auto& [k, v] : object.items()) {
      bool known = false;
      for (std::string_view a : allowed) known = known || k == a;
      if (!known) return bad(key(field, k), "unknown key");
    }
    return {};
  }
  Expected<const Json*> require(const Json& object, const std::string& field, std::string_view name) const {
    auto it = object.find(std::string(name));
    if (it == object.end()) {
      return Error::notFound("required key is missing").inFile(file).atField(key(field, name));
    }
    return &*it;
  }
  Expected<double> number(const Json& v, const std::string& field) const {
    if (!v.is_number()) return bad(field, "expected a number, got " + typeName(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) return bad(field, "expected a finite number");
    return x;
  }
  Expected<double> positive(const Json& v, const std::string& field) const {
    IRA_TRY_ASSIGN(const double x, number(v, field));
    if (!(x > 0)) return bad(field, "expected a number > 0, got " + v.dump());
    return x;
  }
  Expected<int> integer(const Json& v, const std::string& field, int minimum) const {
    if (!v.is_number_integer()) return bad(field, "expected an integer, got " + typeName(v));
    const long long x = v.get<long long>();
    if (x < minimum || x > (1LL << 31) - 1) {
      return bad(field, "expected an integer >= " + std::to_string(minimum) + ", got " + v.dump());
    }
    return static_cast<int>(x);
  }
  Expected<std::string> string(const Json& v, const std::string& field) const {
    if (!v.is_string()) return bad(field, "expected a string, got " + typeName(v));
    return v.get<std::string>();
  }
  Expected<const Json*> array(const Json& v, const std::string& field, std::size_t size = 0) const {
    if (!v.is_array()) return bad(field, "expected an array, got " + typeName(v));
    if (size != 0 && v.size() != size) {
      return bad(field, "expected " + std::to_string(size) + " elements, got " + std::to_string(v.size()));
    }
    return &v;
  }
};

}  // namespace ira::capture::detail
