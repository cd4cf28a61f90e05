#pragma once
// The distances CSV of `uscal evaluate accuracy --distances DIST.csv` (docs/evaluation.md,
// an extension of docs/formats.md part 2): the known separations of labelled points.
//   label_a,label_b,distance_mm
//   pin1,pin2,100.02
// Comma separated, the first non-comment line is the header, lines starting with '#' and
// blank lines are skipped, columns are found by name (order free, unknown columns ignored).
#include <string>
#include <vector>

#include "core/evaluation/reconstruction_accuracy.h"

namespace uscal {

// Throws InputError "file:line: what is wrong" on a missing column, an empty label, a label
// paired with itself, a distance that is not a positive finite number, a row with a
// different number of fields than the header, a repeated pair, or no rows at all.
std::vector<KnownDistance> ReadDistancesCsv(const std::string& path);

// The same on text already in memory; `source` names it in messages.
std::vector<KnownDistance> ParseDistancesCsv(const std::string& text, const std::string& source);

}  // namespace uscal
