#pragma once
// The line found in one frame: a row of the lines CSV (docs/formats.md 2.2). (x1, y1) and
// (x2, y2) are the fitted line's ends where it leaves the ROI, in pixels: the two
// calibration points of Prager 1998 eq. 8.
#include <string>
#include <vector>

namespace uscal {

struct LineRecord {
  int frame = 0;
  bool accepted = false;
  bool has_line = false;  // false: the ends are empty in the CSV
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  int consensus = 0;      // size of the consensus set
  int m = 0;              // maximum possible consensus (Prager 1998 Appendix)
  std::string reason;     // empty when accepted, else a short word: no_edges, low_consensus, ...
};

using LineRecords = std::vector<LineRecord>;

}  // namespace uscal
