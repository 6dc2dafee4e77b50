#include "ira/core/error.h"

namespace ira {

const char* errorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidInput: return "invalid input";
    case ErrorCode::kIo: return "i/o error";
    case ErrorCode::kNotFound: return "not found";
    case ErrorCode::kUnsupported: return "unsupported";
    case ErrorCode::kCancelled: return "cancelled";
    case ErrorCode::kNoConvergence: return "no convergence";
    case ErrorCode::kInternal: return "internal error";
  }
  return "error";
}

std::string Error::message() const {
  std::string out;
  if (!file_.empty()) {
    out += file_;
    if (line_ > 0) out += ":" + std::to_string(line_);
    out += ": ";
  } else if (line_ > 0) {
    out += "line " + std::to_string(line_) + ": ";
  }
  if (!field_.empty()) out += "'" + field_ + "': ";
  out += what_;
  return out;
}

}  // namespace ira
