"""The worked example of docs/formats-conventions.md, "Transforms for 3D Slicer": where the
corners of a PLUS recording's image land in each Slicer scene convention, computed with
Slicer's formulas from the files uscal writes, read by SimpleITK.

  build/.venv/bin/python3 docs/slicer/worked_example.py RECORDING.igs.mha PLUS.tfm RAS.tfm

PLUS.tfm and RAS.tfm: the same calibration from `uscal convert ... --to tfm --slicer-scene
plus` and `--slicer-scene ras`. Prints the Markdown tables the docs show.
"""
import re
import sys

import numpy as np
import SimpleITK as sitk

C = np.diag([-1.0, -1.0, 1.0, 1.0])  # LPS <-> RAS


def resampling(path):
    """F, the 4x4 the ITK file holds (SimpleITK's reading; centre folded in)."""
    t = sitk.ReadTransform(path)
    if t.GetName() == "CompositeTransform":
        t = sitk.CompositeTransform(t).GetNthTransform(0)
    a = sitk.AffineTransform(t)
    m = np.eye(4)
    m[:3, :3] = np.array(a.GetMatrix()).reshape(3, 3)
    c = np.array(a.GetCenter())
    m[:3, 3] = np.array(a.GetTranslation()) + c - m[:3, :3] @ c
    return m


def to_parent(path):
    """Slicer's node matrix after loading the file: C F^-1 C."""
    return C @ np.linalg.inv(resampling(path)) @ C


def first_frame(recording):
    """Image size and frame 0's ProbeToTracker from the metafile header."""
    header = open(recording, "rb").read(200000).split(b"ElementDataFile")[0].decode("latin-1")
    size = [int(x) for x in re.search(r"DimSize = (\d+) (\d+)", header).groups()]
    numbers = re.search(r"Seq_Frame0000_ProbeToTrackerTransform = ([^\n]+)", header).group(1)
    return size, np.array([float(x) for x in numbers.split()]).reshape(4, 4)


def point(m, x):
    return (m @ np.array([x[0], x[1], x[2], 1.0]))[:3]


def mm(v):
    return "(" + ", ".join("%.1f" % x for x in v) + ")"


def main():
    recording, plus_file, ras_file = sys.argv[1:4]
    (w, h), tracker_from_probe = first_frame(recording)
    plus_node, ras_node = to_parent(plus_file), to_parent(ras_file)
    corners = [("top-left (0, 0)", 0, 0), ("top-right (%d, 0)" % (w - 1), w - 1, 0),
               ("bottom-left (0, %d)" % (h - 1), 0, h - 1),
               ("bottom-right (%d, %d)" % (w - 1, h - 1), w - 1, h - 1),
               ("centre (%.1f, %.1f)" % ((w - 1) / 2, (h - 1) / 2), (w - 1) / 2, (h - 1) / 2)]
    print("| pixel | plus: image at RAS (u, v, 0), node P: Probe mm | ... then ProbeToTracker: "
          "Tracker mm | ras: image at RAS (-u, -v, 0), node C P C: RAS mm | ras file in a "
          "SlicerIGT scene: error mm |")
    print("|---|---|---|---|---|")
    for name, u, v in corners:
        in_probe = point(plus_node, (u, v, 0))              # SlicerIGT: pixel at RAS (u, v, 0)
        in_tracker = point(tracker_from_probe, in_probe)
        in_ras = point(ras_node, (-u, -v, 0))               # volume reader: LPS (u, v, 0)
        wrong = point(ras_node, (u, v, 0))                  # a ras file in a SlicerIGT scene
        print("| %s | %s | %s | %s | %.1f |" % (name, mm(in_probe), mm(in_tracker), mm(in_ras),
                                                 np.linalg.norm(wrong - in_probe)))


main()
