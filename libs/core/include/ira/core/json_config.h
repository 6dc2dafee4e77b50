#pragma once
// JSON configuration files whose errors name the file, the line (for syntax errors) and the
// offending key with what was expected: "scene.json: 'lights[2].intensity': expected a number,
// got a string".

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "ira/core/error.h"

namespace ira {

class JsonConfig {
 public:
  // Reads and parses a file. Errors: missing file, syntax error (with line and column).
  static Expected<JsonConfig> load(const std::filesystem::path& path);
  // Parses text; `source` names it in errors (a file name or "<string>").
  static Expected<JsonConfig> parse(std::string_view text, std::string source = "<string>");
  // Wraps an already parsed value.
  JsonConfig(nlohmann::json value, std::string source, std::string keyPrefix = "");

  // Keys are dotted member paths with optional array indices: "render.lights[0].color".
  bool has(std::string_view key) const;

  // The value at key converted to T; error when missing or of the wrong type.
  template <class T>
  Expected<T> get(std::string_view key) const;

  // The value at key, or fallback when the key is absent; error only for a wrong type.
  template <class T>
  Expected<T> getOr(std::string_view key, T fallback) const;

  // The object or array at key as its own config (its errors keep the full key path).
  Expected<JsonConfig> child(std::string_view key) const;

  // Error naming the first member of this object that is not in `allowed` (catches typos).
  Status checkKeys(std::initializer_list<std::string_view> allowed) const;

  const nlohmann::json& json() const { return value_; }
  const std::string& source() const { return source_; }

 private:
  const nlohmann::json* find(std::string_view key) const;
  std::string fullKey(std::string_view key) const;
  Error typeError(std::string_view key, const char* expected, const nlohmann::json& got) const;
  static const char* typeName(const nlohmann::json& value);

  template <class T>
  Expected<T> convert(std::string_view key, const nlohmann::json& value) const;

  nlohmann::json value_;
  std::string source_;
  std::string prefix_;
};

template <class T>
Expected<T> JsonConfig::convert(std::string_view key, const nlohmann::json& value) const {
  if constexpr (std::is_same_v<T, bool>) {
    if (!value.is_boolean()) return typeError(key, "a boolean (true or false)", value);
    return value.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!value.is_number_integer()) return typeError(key, "an integer", value);
    if constexpr (std::is_unsigned_v<T>) {
      if (value.is_number_integer() && value.get<long long>() < 0) {
        return Error::invalidInput("expected a non-negative integer, got " + value.dump())
            .inFile(source_).atField(fullKey(key));
      }
    }
    return value.get<T>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!value.is_number()) return typeError(key, "a number", value);
    return value.get<T>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!value.is_string()) return typeError(key, "a string", value);
    return value.get<std::string>();
  } else {
    try {
      return value.get<T>();
    } catch (const nlohmann::json::exception& e) {
      return Error::invalidInput(std::string("wrong type or shape: ") + e.what())
          .inFile(source_).atField(fullKey(key));
    }
  }
}

template <class T>
Expected<T> JsonConfig::get(std::string_view key) const {
  const nlohmann::json* value = find(key);
  if (value == nullptr) {
    return Error::notFound("required key is missing").inFile(source_).atField(fullKey(key));
  }
  return convert<T>(key, *value);
}

template <class T>
Expected<T> JsonConfig::getOr(std::string_view key, T fallback) const {
  const nlohmann::json* value = find(key);
  if (value == nullptr) return fallback;
  return convert<T>(key, *value);
}

}  // namespace ira
