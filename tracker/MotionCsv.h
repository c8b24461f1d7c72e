#pragma once
// MotionCsv: the long-format CSV that both the tracker (`handdrive track --csv`) and the synthetic
// video generator (its ground truth) write, so one scoring tool reads either.
//
//   frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg
//
// Three rows per frame (right_hand, left_hand, face). `shape` is empty for the face, `roll_deg`
// is empty for the hands. Support rings are not part of the CSV.

#include <expected>
#include <iosfwd>
#include <string>
#include <vector>

#include "tracker/MotionFrame.h"

namespace hd {

inline constexpr const char* kMotionCsvHeader = "frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg";

/// Writes the header line (with its newline).
void writeMotionCsvHeader(std::ostream& out);
/// Writes the three rows of one frame.
void writeMotionCsvRows(std::ostream& out, const MotionFrame& frame);

/// Reads a whole file. Frames come back in file order; a frame missing a part keeps that part's
/// defaults (state Lost). The error is one line naming the file, the line number and what was
/// expected.
std::expected<std::vector<MotionFrame>, std::string> readMotionCsv(const std::string& path);
/// Same, from a stream; `name` is used in error messages.
std::expected<std::vector<MotionFrame>, std::string> readMotionCsv(std::istream& in, const std::string& name);

}  // namespace hd
