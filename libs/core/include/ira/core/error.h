#pragma once
// Recoverable failures: a status or an expected value whose error names the file, the line or
// field, and what was expected (DESIGN.md section 4). Contract violations use IRA_CHECK instead
// (check.h).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace ira {

enum class ErrorCode {
  kInvalidInput,   // malformed or out-of-range content in a file or argument
  kIo,             // the operating system refused a read or write
  kNotFound,       // a file, key or asset does not exist
  kUnsupported,    // a valid but unsupported format or feature
  kCancelled,      // the user interrupted (Ctrl-C) or a progress callback asked to stop
  kNoConvergence,  // a solver stopped before its tolerance
  kInternal,       // a library we call failed for a reason we cannot attribute to the input
};

const char* errorCodeName(ErrorCode code);

// One failure, with where it happened. message() renders "file:line: field 'f': what".
class Error {
 public:
  Error(ErrorCode code, std::string what) : code_(code), what_(std::move(what)) {}

  static Error invalidInput(std::string what) { return {ErrorCode::kInvalidInput, std::move(what)}; }
  static Error io(std::string what) { return {ErrorCode::kIo, std::move(what)}; }
  static Error notFound(std::string what) { return {ErrorCode::kNotFound, std::move(what)}; }
  static Error unsupported(std::string what) { return {ErrorCode::kUnsupported, std::move(what)}; }
  static Error cancelled(std::string what = "interrupted") { return {ErrorCode::kCancelled, std::move(what)}; }
  static Error noConvergence(std::string what) { return {ErrorCode::kNoConvergence, std::move(what)}; }
  static Error internal(std::string what) { return {ErrorCode::kInternal, std::move(what)}; }

  // Fluent location setters; each returns *this so they chain on a temporary.
  Error& inFile(const std::filesystem::path& file) { file_ = file.string(); return *this; }
  Error& atLine(long line) { line_ = line; return *this; }
  Error& atField(std::string field) { field_ = std::move(field); return *this; }

  ErrorCode code() const { return code_; }
  const std::string& file() const { return file_; }
  long line() const { return line_; }  // 0 when not about a line
  const std::string& field() const { return field_; }
  const std::string& what() const { return what_; }

  // "file:line: field 'f': what" with the absent parts left out.
  std::string message() const;

 private:
  ErrorCode code_;
  std::string what_;
  std::string file_;
  long line_ = 0;
  std::string field_;
};

// Thrown only by Expected::value() on an error, i.e. by a caller who did not check.
class BadExpectedAccess : public std::runtime_error {
 public:
  explicit BadExpectedAccess(const Error& error) : std::runtime_error(error.message()), error_(error) {}
  const Error& error() const { return error_; }

 private:
  Error error_;
};

// A value of type T or an Error (std::expected is C++23; GCC 12 runs C++20).
template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : state_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit by design
  Expected(Error error) : state_(std::in_place_index<1>, std::move(error)) {}  // NOLINT

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { check(); return std::get<0>(state_); }
  const T& value() const& { check(); return std::get<0>(state_); }
  T&& value() && { check(); return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T&& operator*() && { return std::move(*this).value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  // Precondition: !ok().
  const Error& error() const { return std::get<1>(state_); }

 private:
  void check() const {
    if (!ok()) throw BadExpectedAccess(std::get<1>(state_));
  }
  std::variant<T, Error> state_;
};

// Success or an Error.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit by design

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  void value() const {
    if (!ok_) throw BadExpectedAccess(error_);
  }
  // Precondition: !ok().
  const Error& error() const { return error_; }

 private:
  Error error_{ErrorCode::kInternal, ""};
  bool ok_ = true;
};

using Status = Expected<void>;

}  // namespace ira

#define IRA_CONCAT_INNER_(a, b) a##b
#define IRA_CONCAT_(a, b) IRA_CONCAT_INNER_(a, b)

// IRA_TRY(expr): evaluates a Status or Expected; on error returns its Error from the caller.
#define IRA_TRY(expr)                                               \
  do {                                                              \
    auto&& IRA_CONCAT_(ira_try_, __LINE__) = (expr);                \
    if (!IRA_CONCAT_(ira_try_, __LINE__)) return IRA_CONCAT_(ira_try_, __LINE__).error(); \
  } while (false)

// IRA_TRY_ASSIGN(lhs, expr): `lhs = *expr` or returns expr's Error. lhs may be a declaration.
#define IRA_TRY_ASSIGN(lhs, expr)                                          \
  auto IRA_CONCAT_(ira_try_value_, __LINE__) = (expr);                     \
  if (!IRA_CONCAT_(ira_try_value_, __LINE__))                              \
    return IRA_CONCAT_(ira_try_value_, __LINE__).error();                  \
  lhs = std::move(*IRA_CONCAT_(ira_try_value_, __LINE__))
