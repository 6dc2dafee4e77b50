#include "ira/capture/head_transforms.h"

#include <cmath>
#include <optional>
#include <string>

#include "ira/core/atomic_file.h"
#include "json_fields.h"

namespace ira::capture {
namespace fs = std::filesystem;
using detail::Fields;
using detail::Json;
using detail::parseJson;

Expected<std::vector<Affine3f>> readHeadTransforms(const fs::path& transformsJson) {
  const fs::path& file = transformsJson;
  IRA_TRY_ASSIGN(const std::string text, readTextFile(file));
  IRA_TRY_ASSIGN(const Json root, parseJson(text, file));
  const Fields f{file};
  if (!root.is_array()) return Error::invalidInput("expected an array of per-frame transforms, got " + Fields::typeName(root)).inFile(file);
  if (root.empty()) return Error::invalidInput("no transforms (empty array)").inFile(file);
  const std::size_t n = root.size();
  std::vector<std::optional<Affine3f>> byFrame(n);
  for (std::size_t e = 0; e < n; ++e) {
    const std::string entry = Fields::index("", e);
    const Json& item = root[e];
    IRA_TRY(f.checkKeys(item, entry, {"frame", "R", "t"}));
    IRA_TRY_ASSIGN(const Json* frameJson, f.require(item, entry, "frame"));
    IRA_TRY_ASSIGN(const int frame, f.integer(*frameJson, Fields::key(entry, "frame"), 0));
    if (std::size_t(frame) >= n) {
      return f.bad(Fields::key(entry, "frame"),
                   "frame " + std::to_string(frame) + " outside 0.." + std::to_string(n - 1) + " (one entry per frame)");
    }
    if (byFrame[std::size_t(frame)]) return f.bad(Fields::key(entry, "frame"), "frame " + std::to_string(frame) + " given twice");
    Affine3f T = Affine3f::Identity();
    const std::string rField = Fields::key(entry, "R");
    IRA_TRY_ASSIGN(const Json* R, f.require(item, entry, "R"));
    IRA_TRY(f.array(*R, rField, 3));
    Mat3d Rd;
    for (std::size_t r = 0; r < 3; ++r) {
      const std::string row = Fields::index(rField, r);
      IRA_TRY(f.array((*R)[r], row, 3));
      for (std::size_t c = 0; c < 3; ++c) {
        IRA_TRY_ASSIGN(const double x, f.number((*R)[r][c], Fields::index(row, c)));
        Rd(Eigen::Index(r), Eigen::Index(c)) = x;
      }
    }
    const double orthogonality = (Rd.transpose() * Rd - Mat3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-3 || Rd.determinant() <= 0) {
      return f.bad(rField, "not a rotation (max |R^T R - I| = " + std::to_string(orthogonality) +
                               ", det = " + std::to_string(Rd.determinant()) + ")");
    }
    const std::string tField = Fields::key(entry, "t");
    IRA_TRY_ASSIGN(const Json* t, f.require(item, entry, "t"));
    IRA_TRY(f.array(*t, tField, 3));
    Vec3d td;
    for (std::size_t c = 0; c < 3; ++c) {
      IRA_TRY_ASSIGN(const double x, f.number((*t)[c], Fields::index(tField, c)));
      td[Eigen::Index(c)] = x;
    }
    T.linear() = Rd.cast<float>();
    T.translation() = td.cast<float>();
    byFrame[std::size_t(frame)] = T;
  }
  std::vector<Affine3f> out;
  out.reserve(n);
  for (const auto& T : byFrame) out.push_back(*T);  // all present: n entries, distinct frames in 0..n-1
  return out;
}

}  // namespace ira::capture
