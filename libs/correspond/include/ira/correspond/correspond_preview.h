#pragma once
// The interactive tool's fast "Update" (issue 9: "an Update button that reruns the solve (fast
// enough to iterate)"): the correspondence at a preview resolution with a cheaper flow.
//
// Based on: Vuvuzela (Ichikari, Alexander, Debevec), course notes
// ../shared/reference/digital-ira-course-notes.txt lines 397-483 (the artist "can then make
// adjustments" and re-run: the loop this mode keeps short).

#include "ira/correspond/correspond_scans.h"

namespace ira::correspond {

// CorrespondParams of the preview: one flow pass (instead of 2), DIS with variational
// refinement stopping its patch search at finest scale 1 (half resolution, instead of 0) with 5
// refinement iterations (instead of 10), albedo and mask warped only (warpAllMaps = false),
// the confidence from luma (greyConfidence), no forward-backward fill (consistencyFill = false:
// one flow less); everything else as CorrespondParams' defaults. Accuracy cost and time are
// measured in docs/correspondence.md (bench/correspond: ira_bench_correspond).
CorrespondParams previewCorrespondParams();

// Every map of `scan` resized to size x size (area averaging when shrinking, image/resize.h);
// normals renormalised, the mask thresholded at 0.5 again. Contract: size >= 1.
ScanMaps resizeScan(const ScanMaps& scan, int size);

// Landmark pixel positions scaled by (toSize / fromSize) on both axes (pixel centres stay centres
// of the same continuous point: image/resize.h). Contract: sizes >= 1.
LandmarkPairs scaleLandmarkPairs(const LandmarkPairs& pairs, int fromSize, int toSize);

}  // namespace ira::correspond
