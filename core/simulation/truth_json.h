#pragma once
// The simulation's ground truth as JSON (formats.md 2.4): `uscal simulate --out S.igs.mha`
// writes it beside the sequence as S.truth.json, so segmentation and calibration can be
// scored by scripts outside uscal.
//
// Keys of the contract: phantom, seed, probe_from_image (16 numbers row-major, pixel -> mm,
// scales included), sx, sy, tracker_from_phantom (16 numbers), image_size [W, H], noise (the
// settings used), features (one entry per frame: frame, points [[u, v], ...], labels).
// Extensions: tip_in_stylus, pivot_in_tracker, outlier_frames, dropout_frames, and the
// noise-free poses true_tracker_from_probe / _phantom / _stylus (16 numbers per frame).
#include <string>

#include "core/simulation/simulator.h"

namespace uscal {

// Atomic: a failed write leaves no file. Throws InputError if the file cannot be written.
void WriteSimulationTruth(const SimulationTruth& truth, const std::string& path);
std::string SimulationTruthJson(const SimulationTruth& truth);

// Throws InputError ("path: key 'x': what is wrong") on unreadable or malformed files.
// options keeps the settings stored under "noise" (and phantom, seed, image size).
SimulationTruth ReadSimulationTruth(const std::string& path);

// "S.truth.json" for "S.igs.mha" (also .igs.mhd, .igs.nrrd, .mha, .mhd, .nrrd; else path +
// ".truth.json").
std::string TruthPathForSequence(const std::string& sequence_path);

}  // namespace uscal
