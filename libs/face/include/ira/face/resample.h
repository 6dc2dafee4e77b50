#pragma once
// Changing a performance's frame rate.

#include "ira/face/performance.h"

namespace ira::face {

// Resamples perf to targetFps. The duration (frameCount - 1) / fps is kept; the result has
// floor(duration * targetFps) + 1 frames (0 for an empty performance), frame i at time
// i / targetFps. Weights are interpolated linearly between the two nearest source frames (so
// they stay in [0, 1]); head and eye angles too, linearly on radians — fine for the small
// per-frame changes of a face capture, but it does not unwrap jumps across ±pi. Timecodes are
// regenerated with formatTimecode at targetFps, starting at the first source timecode (or 0
// when there is none or it does not parse). A target frame that lands on a source frame copies
// it exactly, so 30 -> 60 -> 30 returns the original frames.
// Preconditions (IRA_CHECK): perf.fps > 0, targetFps > 0, matrices have frameCount() rows.
Performance resample(const Performance& perf, double targetFps);

}  // namespace ira::face
