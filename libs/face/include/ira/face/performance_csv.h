#pragma once
// Reading and writing performances as Live Link Face CSV: a header line
//   Timecode,BlendShapeCount,<52 ARKit names>,HeadYaw,HeadPitch,HeadRoll,
//   LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll
// then one line per frame. BlendShapeCount is the number of numeric columns after it (61 for
// the standard layout: 52 shapes + 9 angles).

#include <filesystem>

#include "ira/core/error.h"
#include "ira/face/performance.h"

namespace ira::face {

struct CsvReadOptions {
  // Frames per second of the rows. 0 (default): derived from the timecodes when the file crosses
  // a second boundary (fps = largest FF field + 1, e.g. 30 for frames 00..29), else 30.
  double fps = 0;
  // When true (default) every one of the 52 ARKit shape columns must be present; a missing one
  // is an error "header: missing column 'JawOpen'". When false, the present ones are read.
  bool requireAllArkitShapes = true;
};

// Reads a Live Link Face CSV.
//  - Columns are found by header name, so their order may differ; Timecode and the nine angle
//    columns are required, BlendShapeCount is optional.
//  - Every column other than Timecode, BlendShapeCount and the nine angles is a shape column, in
//    file order. Names that are not ARKit names are kept as extra shapes (so nothing is lost)
//    and listed once in one warning.
//  - Weights outside [0, 1] are clamped, with one warning per file giving the count and the
//    first place (exporters emit tiny negative noise); NaN or infinite values are errors.
//  - CRLF line ends, a UTF-8 BOM and a missing final newline are tolerated; blank lines skipped.
// Errors (ErrorCode::kInvalidInput, naming file, 1-based line and column):
//  empty file; "header: missing column 'HeadYaw'"; a duplicated header column;
//  "file.csv:17: expected 63 values, got 61"; "file.csv:17: 'JawOpen (column 20)': expected a
//  number, got 'abc'" (also for NaN and infinities); a BlendShapeCount that disagrees with the header; a malformed timecode;
//  a file with a header but no frames. A missing file is ErrorCode::kIo/kNotFound.
Expected<Performance> readPerformanceCsv(const std::filesystem::path& path,
                                         const CsvReadOptions& options = {});

// Writes perf in the layout above (shapes in perf.shapeNames order, then the nine angles),
// atomically. Timecodes are perf.timecodes when it has one per frame, else generated from
// frame / fps starting at 0. Each number is printed with 5 decimals when that reads back to
// the identical float (true for anything read from a 5-decimal file), else in the shortest form
// that does, so write -> read reproduces every float exactly.
// Precondition (IRA_CHECK): matrix sizes agree with shapeNames and frameCount().
Status writePerformanceCsv(const std::filesystem::path& path, const Performance& perf);

}  // namespace ira::face
