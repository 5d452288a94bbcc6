// The per-frame CSV of DESIGN section 4 (fixed core columns), written by `process --csv` and by the REST
// export: one row per frame and person; joint cells empty where the model level does not estimate the joint;
// metric cells empty where they are not yet known (speed in the first frames). Column documentation:
// proto/frames_csv.md. Pure formatting, no I/O. Thread-safety: stateless.
#pragma once

#include <string>
#include <vector>

#include "core/result.h"

namespace smc::core {

// The header line (without newline) and the column names in order.
const std::vector<std::string>& frame_csv_columns();
std::string frame_csv_header();
// Appends one line per person of the frame (none when nobody was found) to out.
void append_frame_csv_rows(const FrameResult& frame, std::string& out);

}  // namespace smc::core
