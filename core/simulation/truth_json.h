#pragma once
// The simulation's ground truth as JSON (docs/formats.md 2.4): `uscal simulate --out S.igs.mha`
// writes it beside the sequence as S.truth.json, so segmentation and calibration can be
// scored by scripts outside uscal.
//
// Keys of the contract: phantom, seed, probe_from_image (16 numbers row-major, pixel -> mm,
// scales included), sx, sy, tracker_from_phantom (16 numbers), image_size [W, H], noise (the
// settings used), features (one entry per frame: frame, points [[u, v], ...], labels).
// Extensions: tip_in_stylus, pivot_in_tracker, outlier_frames, dropout_frames, and the
// noise-free poses true_tracker_from_probe / _phantom / _stylus (16 numbers per frame), and
// for an operator who follows advice, operator: {heard: [{time_s, motions}], reactions:
// [{motion, advised_s, start_s, full_s}]} (the heard list makes the scan again).
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/io/sequence_metafile.h"
#include "core/simulation/simulator.h"

namespace uscal {

// Atomic: a failed write leaves no file. Throws InputError if the file cannot be written.
void WriteSimulationTruth(const SimulationTruth& truth, const std::string& path);
std::string SimulationTruthJson(const SimulationTruth& truth);  // with its "scan_id"
// The truth's "operator" object alone (for a live report); "null" for other protocols.
std::string OperatorLogJson(const SimulationOptions& options);

// The id that ties a simulated sequence to its truth: a hash of the truth's content (not a
// random draw, so the same options still give the same bytes, and another run another id).
// "scan_id" in the truth, the header key UscalScanId in the sequence.
std::string ScanIdOf(const SimulationTruth& truth);
inline constexpr const char* kScanIdHeaderKey = "UscalScanId";

// `sequence` and the JSON object `truth` beside it (TruthPathForSequence) as a pair carrying
// one scan id: UscalScanId in the sequence's header, "scan_id" in the truth, the hash of the
// truth without it. Both are made and written to temporary files first; the truth is renamed
// right after the sequence, so only a kill between two renames can leave a new sequence
// beside an old truth, and then the ids differ and CheckSameScan refuses the pair.
void WriteSequenceWithTruth(TrackedSequence* sequence, nlohmann::json truth,
                            const std::string& sequence_path,
                            const SequenceWriteOptions& options = {});
// S.igs.mha (or .mhd, .nrrd) and S.truth.json, as WriteSequenceWithTruth.
void WriteSimulatedScan(SimulatedScan* scan, const std::string& sequence_path,
                        const SequenceWriteOptions& options = {});

// Wherever a sequence and its truth are read together: throws InputError naming the truth
// when the JSON file `truth_path` carries a scan_id that is not the UscalScanId of
// `sequence_path`. A JSON file without a scan_id (a truth written before ids, `uscal
// pivot`'s TIP.json) cannot be checked and passes.
void CheckSameScan(const std::string& sequence_path, const std::string& truth_path);

// The truth beside `sequence_path` (TruthPathForSequence), checked to belong to it
// (CheckSameScan).
SimulationTruth ReadSimulationTruthOf(const std::string& sequence_path);

// Throws InputError ("path: key 'x': what is wrong") on unreadable or malformed files.
// options keeps the settings stored under "noise" (and phantom, seed, image size).
SimulationTruth ReadSimulationTruth(const std::string& path);

// "S.truth.json" for "S.igs.mha" (also .igs.mhd, .igs.nrrd, .mha, .mhd, .nrrd; else path +
// ".truth.json").
std::string TruthPathForSequence(const std::string& sequence_path);
// The sequence's path with its extension (.igs.mha, ...) replaced by `suffix`
// (".lines.csv" for a live calibration's observations).
std::string PathBesideSequence(const std::string& sequence_path, const std::string& suffix);

}  // namespace uscal
