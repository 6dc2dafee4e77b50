#include "ira/core/json_config.h"

#include <algorithm>
#include <cctype>

#include "ira/core/atomic_file.h"

namespace ira {

namespace {

// 1-based line and column of a byte offset.
std::pair<long, long> lineAndColumn(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  long line = 1;
  long column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace

JsonConfig::JsonConfig(nlohmann::json value, std::string source, std::string keyPrefix)
    : value_(std::move(value)), source_(std::move(source)), prefix_(std::move(keyPrefix)) {}

Expected<JsonConfig> JsonConfig::load(const std::filesystem::path& path) {
  IRA_TRY_ASSIGN(std::string text, readTextFile(path));
  return parse(text, path.string());
}

Expected<JsonConfig> JsonConfig::parse(std::string_view text, std::string source) {
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based position of the failing character.
    const auto [line, column] = lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    return Error::invalidInput("invalid JSON at column " + std::to_string(column) + ": " + what)
        .inFile(source).atLine(line);
  }
  return JsonConfig(std::move(value), std::move(source));
}

std::string JsonConfig::fullKey(std::string_view key) const {
  if (prefix_.empty()) return std::string(key);
  if (key.empty()) return prefix_;
  if (key.front() == '[') return prefix_ + std::string(key);
  return prefix_ + "." + std::string(key);
}

const nlohmann::json* JsonConfig::find(std::string_view key) const {
  const nlohmann::json* node = &value_;
  std::size_t i = 0;
  while (i < key.size()) {
    if (key[i] == '.') {
      ++i;
      continue;
    }
    if (key[i] == '[') {
      const std::size_t close = key.find(']', i);
      if (close == std::string_view::npos || !node->is_array()) return nullptr;
      std::size_t index = 0;
      for (std::size_t k = i + 1; k < close; ++k) {
        if (!std::isdigit(static_cast<unsigned char>(key[k]))) return nullptr;
        index = index * 10 + static_cast<std::size_t>(key[k] - '0');
      }
      if (index >= node->size()) return nullptr;
      node = &(*node)[index];
      i = close + 1;
      continue;
    }
    std::size_t end = i;
    while (end < key.size() && key[end] != '.' && key[end] != '[') ++end;
    if (!node->is_object()) return nullptr;
    auto it = node->find(std::string(key.substr(i, end - i)));
    if (it == node->end()) return nullptr;
    node = &*it;
    i = end;
  }
  return node;
}

bool JsonConfig::has(std::string_view key) const { return find(key) != nullptr; }

const char* JsonConfig::typeName(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return "null";
    case nlohmann::json::value_t::object: return "an object";
    case nlohmann::json::value_t::array: return "an array";
    case nlohmann::json::value_t::string: return "a string";
    case nlohmann::json::value_t::boolean: return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned: return "an integer";
    case nlohmann::json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

Error JsonConfig::typeError(std::string_view key, const char* expected, const nlohmann::json& got) const {
  return Error::invalidInput(std::string("expected ") + expected + ", got " + typeName(got))
      .inFile(source_).atField(fullKey(key));
}

Expected<JsonConfig> JsonConfig::child(std::string_view key) const {
  const nlohmann::json* value = find(key);
  if (value == nullptr) return Error::notFound("required key is missing").inFile(source_).atField(fullKey(key));
  if (!value->is_object() && !value->is_array()) return typeError(key, "an object or an array", *value);
  return JsonConfig(*value, source_, fullKey(key));
}

Status JsonConfig::checkKeys(std::initializer_list<std::string_view> allowed) const {
  if (!value_.is_object()) return typeError("", "an object", value_);
  for (const auto& [name, unused] : value_.items()) {
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      return Error::invalidInput("unknown key; expected one of: " + list).inFile(source_).atField(fullKey(name));
    }
  }
  return {};
}

}  // namespace ira
