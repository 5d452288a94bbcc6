// Maps the pixel quantities of a frame's results between two sizes of the same rectified image (issue 7,
// `--process-size`): the pipeline works at the processing size and reports in the camera's rectified pixels,
// and the overlay preview is drawn back at the processing size. Pixel centres map as u' = (u + 0.5) k - 0.5,
// rectangle edges and lengths as x' = x k, areas by k^2; metric quantities do not change.
// Thread-safety: stateless.
#pragma once

#include "core/result.h"

namespace smc::preview {

// k = (target size) / (source size), the same along both axes.
void scale_pixels(core::FrameResult& frame, double k);

}  // namespace smc::preview
