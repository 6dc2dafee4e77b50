#pragma once
// Private to the OBJ reader: a cursor over OBJ text that knows the lexical rules documented in
// ira/mesh/obj_io.h (blanks, '\' line continuations, '#' comments, statement ends) and parses
// numbers in place with std::from_chars, without allocating.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

namespace ira::mesh::detail {

inline bool isObjBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Counts of the statements the reader stores, from a quick pre-pass (used to reserve memory).
struct ObjStatementCounts {
  std::size_t positions = 0;
  std::size_t uvs = 0;
  std::size_t normals = 0;
  std::size_t faces = 0;
};

// Counts lines starting with "v ", "vt", "vn" and "f " (an estimate: continuations and
// indented lines are not looked at).
ObjStatementCounts countObjStatements(std::string_view text);

// Offset of the first byte below 0x20 other than tab, LF and CR, or npos.
std::size_t findControlByte(std::string_view text);

// 1-based line number of the byte at offset.
long lineNumberAt(std::string_view text, std::size_t offset);

// The token starting at `begin` (up to a blank, line end, '#' or end of text), at most 40 bytes,
// with bytes outside printable ASCII written as \xNN, for error messages.
std::string describeObjToken(const char* begin, const char* end);

enum class NumberStatus { kOk, kInvalid, kOutOfRange };

class ObjScanner {
 public:
  explicit ObjScanner(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

  const char* cursor() const { return p_; }
  const char* end() const { return end_; }
  bool done() const { return p_ == end_; }
  long line() const { return line_; }  // 1-based physical line of the cursor

  // Skips blanks and line continuations.
  void skipBlanks() {
    for (;;) {
      while (p_ != end_ && isObjBlank(*p_)) ++p_;
      if (p_ == end_ || *p_ != '\\' || !skipContinuation()) return;
    }
  }

  // True at the end of the current statement: end of text, a newline or a comment.
  bool atStatementEnd() const { return p_ == end_ || *p_ == '\n' || *p_ == '#'; }

  // Skips what is left of the statement, including its comment, and the newline that ends it.
  void skipStatement() {
    for (;;) {
      while (p_ != end_ && *p_ != '\n' && *p_ != '#' && *p_ != '\\') ++p_;
      if (p_ != end_ && *p_ == '\\') {
        if (!skipContinuation()) ++p_;
        continue;
      }
      break;
    }
    endStatement();
  }

  // Precondition: atStatementEnd(). Moves past the comment, if any, and the newline.
  void endStatement() {
    if (p_ != end_ && *p_ == '#') {
      const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
      p_ = nl != nullptr ? static_cast<const char*>(nl) : end_;
    }
    if (p_ != end_) {
      ++p_;
      ++line_;
    }
  }

  // The token at the cursor (up to a delimiter), and moves past it. Empty at a statement end.
  std::string_view readToken() {
    const char* begin = p_;
    while (!isDelimiterAt(p_)) ++p_;
    return {begin, static_cast<std::size_t>(p_ - begin)};
  }

  // Parses a float at the cursor, which must then be followed by a delimiter. On kOk moves past
  // it; otherwise the cursor stays at the token.
  NumberStatus readFloat(float& out) {
    const char* s = p_;
    if (s != end_ && *s == '+' && s + 1 != end_ && (isDigit(s[1]) || s[1] == '.')) ++s;
    const std::from_chars_result r = std::from_chars(s, end_, out);
    if (r.ec == std::errc::invalid_argument || !isDelimiterAt(r.ptr)) return NumberStatus::kInvalid;
    if (r.ec == std::errc::result_out_of_range) {
      // Too small for a float: flush to (signed) zero or a subnormal; too large: an error.
      double wide = 0.0;
      const std::from_chars_result rd = std::from_chars(s, r.ptr, wide);
      if (rd.ec != std::errc() || !(wide < 1.0 && wide > -1.0)) return NumberStatus::kOutOfRange;
      out = static_cast<float>(wide);
    }
    p_ = r.ptr;
    return NumberStatus::kOk;
  }

  // Parses a signed decimal integer at the cursor (no delimiter needed after it). On kOk moves
  // past it.
  NumberStatus readInteger(std::int64_t& out) {
    const std::from_chars_result r = std::from_chars(p_, end_, out);
    if (r.ec == std::errc::invalid_argument) return NumberStatus::kInvalid;
    if (r.ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
    p_ = r.ptr;
    return NumberStatus::kOk;
  }

  // True when the cursor is at character c; then moves past it.
  bool consume(char c) {
    if (p_ != end_ && *p_ == c) {
      ++p_;
      return true;
    }
    return false;
  }

  // True when a token ends at q: end of text, blank, newline, comment or line continuation.
  bool isDelimiterAt(const char* q) const {
    if (q == end_) return true;
    const char c = *q;
    return isObjBlank(c) || c == '\n' || c == '#' || (c == '\\' && isContinuationAt(q));
  }

  // The rest of the statement with continuations replaced by one space and the outer blanks
  // trimmed; moves to the statement end.
  std::string readRestOfStatement() {
    std::string out;
    for (;;) {
      const char* begin = p_;
      while (p_ != end_ && *p_ != '\n' && *p_ != '#' && *p_ != '\\') ++p_;
      out.append(begin, p_);
      if (p_ != end_ && *p_ == '\\') {
        if (skipContinuation()) {
          out += ' ';
        } else {
          out += '\\';
          ++p_;
        }
        continue;
      }
      break;
    }
    std::size_t first = 0;
    while (first < out.size() && isObjBlank(out[first])) ++first;
    std::size_t last = out.size();
    while (last > first && isObjBlank(out[last - 1])) --last;
    return out.substr(first, last - first);
  }

 private:
  static bool isDigit(char c) { return c >= '0' && c <= '9'; }

  // q points at '\': true when only blanks follow it up to a newline or the end of text.
  bool isContinuationAt(const char* q) const {
    ++q;
    while (q != end_ && isObjBlank(*q)) ++q;
    return q == end_ || *q == '\n';
  }

  // Cursor at '\': when it is a continuation, moves past its newline and returns true.
  bool skipContinuation() {
    const char* q = p_ + 1;
    while (q != end_ && isObjBlank(*q)) ++q;
    if (q == end_) {
      p_ = q;
      return true;
    }
    if (*q != '\n') return false;
    p_ = q + 1;
    ++line_;
    return true;
  }

  const char* p_;
  const char* end_;
  long line_ = 1;
};

}  // namespace ira::mesh::detail
