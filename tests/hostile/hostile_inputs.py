#!/usr/bin/env python3
"""Hostile inputs against the real `uscal` executable, every reader, every command that reads.

Builds the cases in a temporary folder (endless and blocking inputs: /dev/zero, /dev/urandom,
a FIFO, a directory; broken files: empty, binary, truncated, header-only, over the size cap;
absurd numbers: 1e300, NaN, inf, all-zero and scaled rotations, bottom rows that are not
0 0 0 1; outputs over inputs) and runs each. A refused input must end in under 2 s (of CPU;
wall time under 10 s) with exit code 2 and exactly one line on stderr naming the input file;
an accepted one (a UTF-8 byte order mark, Latin-1 text) with exit 0 and the same description
as the clean file. Prints one line per unclean case and the tally; exits 1 when any case is
unclean.

usage: hostile_inputs.py USCAL [--keep] [--list]
"""
import hashlib
import os
import re
import resource
import shutil
import stat
import subprocess
import sys
import tempfile
import time

# A case must cost under 2 s. Judged on the child's CPU time, so that a machine busy with
# other work (a parallel build) does not fail the test; the wall time must stay under
# HANG_LIMIT_S (a FIFO that blocks, /dev/zero read forever). Both maxima are printed.
TIME_LIMIT_S = 2.0
HANG_LIMIT_S = 10.0
ALL = "all"
# Generic inputs given to every command that reads the kind; the others go to its first.
EVERY_COMMAND = ("dev_zero", "dev_urandom", "fifo", "directory")
EXIT_BAD_INPUT = 2


class Case:
    def __init__(self, name, argv, expect="refuse", names=None, check=None, shows=None):
        self.name = name
        self.argv = argv
        self.expect = expect      # "refuse" or "accept"
        self.names = names        # the path the one-line message must contain
        self.check = check        # extra check after the run: returns a problem or None
        self.shows = shows        # accepted: text stdout must hold (else: the clean description)


def run(uscal, argv, cwd):
    """exit code, stdout, stderr, wall seconds, CPU seconds (user + system) of the child."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    try:
        done = subprocess.run([uscal] + argv, cwd=cwd, stdin=subprocess.DEVNULL,
                              capture_output=True, timeout=HANG_LIMIT_S)
        code, out, err = done.returncode, done.stdout, done.stderr
    except subprocess.TimeoutExpired as expired:
        code, out, err = "timeout", expired.stdout or b"", expired.stderr or b""
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return code, out, err, wall, cpu


# --- the clean files every case starts from ------------------------------------------------

POSE_COLUMNS = ["ProbeToTracker_%d%d" % (r, c) for r in range(3) for c in range(4)]
TOOL_COLUMNS = ["ToolToTracker_%d%d" % (r, c) for r in range(3) for c in range(4)]


def pose_cells(k):
    """A rigid pose: a rotation about z by k degrees-ish (exact enough) and a translation."""
    import math
    a = 0.1 * k
    ca, sa = math.cos(a), math.sin(a)
    rows = [[ca, -sa, 0, 100 + k], [sa, ca, 0, 50 - k], [0, 0, 1, 20 + 2 * k]]
    return ["%.12g" % v for row in rows for v in row]


def points_csv(rows=6):
    lines = [",".join(["frame", "label", "u", "v"] + POSE_COLUMNS)]
    for k in range(rows):
        cells = [str(k), "P%d" % (k % 2), str(100 + k), str(200 + k)] + pose_cells(k)
        lines.append(",".join(cells))
    return "\n".join(lines) + "\n"


def poses_csv(rows=12):
    lines = [",".join(TOOL_COLUMNS)] + [",".join(pose_cells(k)) for k in range(rows)]
    return "\n".join(lines) + "\n"


IGSTK = """<?xml version="1.0" encoding="UTF-8"?>
<precomputed_transform>
  <description>US calibration - Crosswire Phantom</description>
  <computation_date>2011 Jan 16 15:47:28</computation_date>
  <transformation estimation_error="0.4281934697">
    0.1538730166 -0.0058332995 0.0013026667 -92.1328221666
    -0.0004171231 -0.0056774548 0.9993122957 -1.3737261672
    -0.0058393730 -0.1533074177 -0.0370572362 -33.3226485357
  </transformation>
</precomputed_transform>
"""
IGSTK_AFFINE = ("0.1538730166 -0.0058332995 0.0013026667 -92.1328221666\n"
                "    -0.0004171231 -0.0056774548 0.9993122957 -1.3737261672\n"
                "    -0.0058393730 -0.1533074177 -0.0370572362 -33.3226485357")

PLUS_MATRIX = "0.1 0 0 10 0 0.1 0 20 0 0 0.1 30 0 0 0 1"
PLUS = """<?xml version="1.0" encoding="UTF-8"?>
<CoordinateDefinitions>
  <Transform From="Image" To="Probe" Matrix="%s" Error="0.5" />
</CoordinateDefinitions>
"""

TFM_PARAMETERS = "10 0 0 0 10 0 0 0 10 -5 -6 -7"
TFM = """#Insight Transform File V1.0
#Transform 0
Transform: AffineTransform_double_3_3
Parameters: %s
FixedParameters: 0 0 0
"""

PHANTOM = """{"name": "two wires", "units": "mm", "wires": [
  {"name": "w1", "from": [0, 0, 0], "to": [0, 0, 40]},
  {"name": "w2", "from": [10, 0, 0], "to": [10, 0, 40]}]}
"""

DISTANCES = "label_a,label_b,distance_mm\nP0,P1,10\n"


def write(path, data):
    with open(path, "wb") as f:
        f.write(data.encode("utf-8") if isinstance(data, str) else data)
    return path


def make_clean_files(uscal, work):
    clean = {}
    seq = os.path.join(work, "clean.igs.mha")
    mhd = os.path.join(work, "clean.igs.mhd")
    for path in (seq, mhd):
        code, _, err, _, _ = run(uscal, ["simulate", "--phantom", "single-wall", "--frames", "40",
                                      "--width", "64", "--height", "48", "--out", path], work)
        if code != 0:
            sys.exit("cannot make the clean sequence: " + err.decode(errors="replace"))
    clean["seq"] = seq
    clean["mhd"] = mhd
    lines = os.path.join(work, "clean_lines.csv")
    code, _, err, _, _ = run(uscal, ["detect-lines", seq, "--roi", "0,0,64,48", "--out", lines],
                          work)
    if code != 0:
        sys.exit("cannot make the clean lines: " + err.decode(errors="replace"))
    clean["lines"] = lines
    clean["points"] = write(os.path.join(work, "clean_points.csv"), points_csv())
    clean["poses"] = write(os.path.join(work, "clean_poses.csv"), poses_csv())
    clean["igstk"] = write(os.path.join(work, "clean_igstk.xml"), IGSTK)
    clean["plus"] = write(os.path.join(work, "clean_plus.xml"), PLUS % PLUS_MATRIX)
    clean["tfm"] = write(os.path.join(work, "clean.tfm"), TFM % TFM_PARAMETERS)
    clean["phantom"] = write(os.path.join(work, "clean_phantom.json"), PHANTOM)
    clean["distances"] = write(os.path.join(work, "clean_distances.csv"), DISTANCES)
    # Every clean file must be accepted, or the cases below prove nothing.
    for kind, path in clean.items():
        if kind in ("distances", "poses", "mhd"):
            continue  # info does not read these (pivot and evaluate do)
        code, _, err, _, _ = run(uscal, ["info", path], work)
        if code != 0:
            sys.exit("the clean %s file is refused: %s" % (kind, err.decode(errors="replace")))
    return clean


# --- the commands that read each kind (a slot is a kind and a command line) ---------------

def slots(clean, out):
    """kind -> list of (command name, function of the input path -> argv)."""
    o = lambda name: os.path.join(out, name)
    return {
        "seq": [
            ("info", lambda p: ["info", p]),
            ("detect-lines", lambda p: ["detect-lines", p, "--roi", "0,0,64,48",
                                        "--out", o("lines.csv")]),
            ("temporal-calibrate", lambda p: ["temporal-calibrate", p]),
            ("pivot", lambda p: ["pivot", "--sequence", p, "--tool", "Probe",
                                 "--out", o("tip.json")]),
            ("calibrate", lambda p: ["calibrate", "--phantom", "single-wall", "--sequence", p,
                                     "--lines", clean["lines"], "--out", o("cal.xml")]),
        ],
        "points": [
            ("info", lambda p: ["info", p]),
            ("calibrate", lambda p: ["calibrate", "--phantom", "cross-wire", "--points", p,
                                     "--out", o("cal.xml")]),
            ("evaluate", lambda p: ["evaluate", "reconstruction", "--calibration", clean["igstk"],
                                    "--points", p, "--html", o("r.html")]),
        ],
        "lines": [
            ("info", lambda p: ["info", p]),
            ("calibrate", lambda p: ["calibrate", "--phantom", "single-wall",
                                     "--sequence", clean["seq"], "--lines", p,
                                     "--out", o("cal.xml")]),
        ],
        "igstk": [
            ("info", lambda p: ["info", p]),
            ("convert", lambda p: ["convert", p, "--to", "plus", "--out", o("c.xml")]),
            ("evaluate", lambda p: ["evaluate", "reconstruction", "--calibration", p,
                                    "--points", clean["points"]]),
        ],
        "plus": [
            ("info", lambda p: ["info", p]),
            ("convert", lambda p: ["convert", p, "--to", "igstk", "--out", o("c.xml")]),
        ],
        "tfm": [
            ("info", lambda p: ["info", p]),
            ("convert", lambda p: ["convert", p, "--to", "igstk", "--out", o("c.xml")]),
        ],
        "phantom": [
            ("info", lambda p: ["info", p]),
            ("calibrate", lambda p: ["calibrate", "--phantom", "wire", "--phantom-def", p,
                                     "--points", clean["points"], "--out", o("cal.xml")]),
            ("simulate", lambda p: ["simulate", "--phantom", "wire", "--phantom-def", p,
                                    "--frames", "5", "--out", o("s.igs.mha")]),
        ],
        "poses": [
            ("pivot", lambda p: ["pivot", "--poses", p, "--out", o("tip.json")]),
        ],
        "distances": [
            ("evaluate", lambda p: ["evaluate", "accuracy", "--calibration", clean["igstk"],
                                    "--points", clean["points"], "--distances", p]),
        ],
    }


EXTENSION = {"seq": ".igs.mha", "points": ".csv", "lines": ".csv", "igstk": ".xml", "plus": ".xml",
             "tfm": ".tfm", "phantom": ".json", "poses": ".csv", "distances": ".csv"}
SIZE_CAP_MB = {".csv": 256, ".xml": 16, ".json": 16, ".tfm": 16}


def generic_inputs(kind, clean, work):
    """Inputs that every reader must refuse, whatever its format: name -> path."""
    ext = EXTENSION[kind]
    folder = os.path.join(work, "generic_" + kind)
    os.makedirs(folder)
    path = lambda name: os.path.join(folder, name + ext)
    inputs = {"dev_zero": "/dev/zero", "dev_urandom": "/dev/urandom"}
    fifo = path("fifo")
    os.mkfifo(fifo)
    inputs["fifo"] = fifo
    directory = path("directory")
    os.mkdir(directory)
    inputs["directory"] = directory
    inputs["absent"] = path("absent")
    inputs["empty"] = write(path("empty"), b"")
    link = path("link_to_dev_zero")
    os.symlink("/dev/zero", link)
    inputs["symlink_to_dev_zero"] = link
    inputs["binary_nul"] = write(path("binary"), bytes(range(256)) * 64)
    inputs["random_bytes"] = write(path("random"), hashlib.sha256(kind.encode()).digest() * 2000)
    with open(clean[kind], "rb") as f:
        body = f.read()
    half = len(body) // 2
    if ext == ".csv":
        half = body.index(b",", half) + 1  # a row cut after a comma: cells are missing
    inputs["truncated_half"] = write(path("truncated"), body[:half])
    inputs["truncated_to_10_bytes"] = write(path("truncated10"), body[:10])
    if ext in SIZE_CAP_MB:
        # Sparse: over the cap without writing it; the cap must refuse it before reading.
        huge = path("huge")
        with open(huge, "wb") as f:
            f.write(body)
            f.truncate((SIZE_CAP_MB[ext] + 1) * 1000 * 1000)
        inputs["over_size_cap"] = huge
    return inputs


def replace_once(text, old, new):
    if old not in text:
        raise SystemExit("hostile_inputs.py: '%s' not in the clean file" % old)
    return text.replace(old, new, 1)


def csv_cell(text, column, row, value):
    """The CSV text with the cell of `column` in data row `row` replaced."""
    lines = text.split("\n")
    header = lines[0].split(",")
    cells = lines[1 + row].split(",")
    cells[header.index(column)] = value
    lines[1 + row] = ",".join(cells)
    return "\n".join(lines)


def csv_cells(text, columns, row, values):
    for column, value in zip(columns, values):
        text = csv_cell(text, column, row, value)
    return text


def specific_inputs(kind, clean, work):
    """Format-specific broken files: name -> (path, expect, what info must show or None)."""
    folder = os.path.join(work, "specific_" + kind)
    os.makedirs(folder)
    ext = EXTENSION[kind]
    with open(clean[kind], "rb") as f:
        raw = f.read()
    made = {}

    def add(name, data, expect="refuse", shows=None, commands=None):
        made[name] = (write(os.path.join(folder, name + ext), data), expect, shows, commands)

    if kind in ("points", "poses"):
        text = raw.decode()
        pose = POSE_COLUMNS if kind == "points" else TOOL_COLUMNS
        zero = ["0"] * 12
        scaled = ["2", "0", "0", "1", "0", "2", "0", "1", "0", "0", "2", "1"]
        reflection = ["1", "0", "0", "1", "0", "1", "0", "1", "0", "0", "-1", "1"]
        add("translation_1e300", csv_cell(text, pose[3], 1, "1e300"), commands=ALL)
        add("translation_11m", csv_cell(text, pose[7], 2, "11000"))
        add("translation_nan", csv_cell(text, pose[11], 0, "nan"))
        add("rotation_inf", csv_cell(text, pose[0], 0, "inf"))
        add("all_zero_pose", csv_cells(text, pose, 1, zero))
        add("scaled_rotation", csv_cells(text, pose, 1, scaled))
        add("reflection", csv_cells(text, pose, 1, reflection))
        add("header_only", text.split("\n")[0] + "\n", commands=ALL)
        add("comment_only", "# nothing here\n")
        add("missing_pose_column", text.replace(pose[5], "Other", 1))
        add("cell_count_mismatch", text.replace("\n", ",extra\n", 2))
        add("unterminated_quote", csv_cell(text, pose[1], 0, '"0.5'))
        add("word_in_number", csv_cell(text, pose[2], 0, "zero"))
        add("nul_in_row", text.replace("\n", "\n\x00", 2))
        add("bom_then_valid", "\ufeff" + text, "accept")
        if kind == "points":
            add("u_1e300", csv_cell(text, "u", 0, "1e300"), commands=ALL)
            add("v_nan", csv_cell(text, "v", 1, "NaN"))
            add("u_inf", csv_cell(text, "u", 2, "-inf"))
            add("u_beyond_100000_px", csv_cell(text, "u", 3, "250000"))
            add("frame_negative", csv_cell(text, "frame", 0, "-1"))
            add("frame_huge", csv_cell(text, "frame", 0, "99999999999999999999"))
            add("duplicate_column", text.replace("label", "u", 1))
            add("missing_u", text.replace(",u,", ",x,", 1))
            add("latin1_label", text.replace("P0", "Z\u00fcrich", 1).encode("latin-1"), "accept",
                "Z\u00fcrich 1")
            add("bom_header_only", "\ufeff" + text.split("\n")[0] + "\n")
    elif kind == "lines":
        text = raw.decode()
        add("x1_1e300", csv_cell(text, "x1", 0, "1e300"))
        add("y2_nan", csv_cell(text, "y2", 0, "nan"))
        add("accepted_2", csv_cell(text, "accepted", 0, "2"))
        add("frame_beyond_sequence", csv_cell(text, "frame", 0, "100000"), commands=["calibrate"])
        add("header_only", text.split("\n")[0] + "\n")
        add("missing_consensus", text.replace("consensus", "agreement", 1))
        add("bom_then_valid", "\ufeff" + text, "accept")
    elif kind == "igstk":
        text = raw.decode()
        add("all_zero_affine", replace_once(text, IGSTK_AFFINE, " ".join(["0"] * 12)), commands=ALL)
        add("translation_1e300", replace_once(text, "-92.1328221666", "1e300"))
        add("translation_11m", replace_once(text, "-92.1328221666", "-11000"))
        add("nan_entry", replace_once(text, "0.1538730166", "nan"))
        add("perspective_21", replace_once(text, IGSTK_AFFINE, " ".join(["1"] * 21)))
        add("rigid_bad_quaternion", replace_once(text, IGSTK_AFFINE, "0 0 0 5 1 2 3"))
        add("rigid_translation_1e300", replace_once(text, IGSTK_AFFINE, "0 0 0 1 1e300 2 3"))
        add("estimation_error_word", replace_once(text, "0.4281934697", "small"))
        add("second_root", text + "<precomputed_transform/>\n")
        add("entity_expansion", '<?xml version="1.0"?><!DOCTYPE a [<!ENTITY b "' + "x" * 100 +
            '"><!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;">]>' +
            "<precomputed_transform>&c;</precomputed_transform>")
        add("bom_then_valid", "\ufeff" + text, "accept")
        latin1 = text.replace("Crosswire", "Crossw\u00efre").encode("latin-1")
        add("latin1_description", latin1, "accept", "Crossw\u00efre")
    elif kind == "plus":
        text = raw.decode()
        add("bottom_row_5555", replace_once(text, "0 0 0 1\"", "5 5 5 5\""), commands=ALL)
        add("all_zero_matrix", replace_once(text, PLUS_MATRIX, " ".join(["0"] * 16)))
        add("translation_1e300", replace_once(text, " 10 ", " 1e300 "))
        add("nan_entry", replace_once(text, "0.1 0 0", "nan 0 0"))
        add("fifteen_numbers", replace_once(text, PLUS_MATRIX, " ".join(["1"] * 15)))
        add("no_image_to_probe", text.replace("From=\"Image\"", "From=\"Stylus\""))
        add("bom_then_valid", "\ufeff" + text, "accept")
    elif kind == "tfm":
        text = raw.decode()
        add("all_zero_parameters", replace_once(text, TFM_PARAMETERS, " ".join(["0"] * 12)))
        add("translation_1e300", replace_once(text, "-5 -6 -7", "1e300 -6 -7"))
        add("nan_parameter", replace_once(text, "10 0 0 0", "nan 0 0 0"))
        add("eleven_parameters", replace_once(text, TFM_PARAMETERS, " ".join(["1"] * 11)))
        add("unknown_transform_type",
            text.replace("AffineTransform_double_3_3", "BSplineTransform"))
        add("bom_then_valid", "\ufeff" + text, "accept")
    elif kind == "phantom":
        text = raw.decode()
        add("coordinate_1e300", replace_once(text, "[0, 0, 40]", "[0, 0, 1e300]"), commands=ALL)
        add("coordinate_11m", replace_once(text, "[0, 0, 40]", "[0, 0, 11000]"))
        add("coordinate_overflow", replace_once(text, "[0, 0, 40]", "[0, 0, 1e99999]"))
        add("coordinate_nan", replace_once(text, "[0, 0, 40]", "[0, 0, NaN]"))
        add("wire_of_zero_length", replace_once(text, "[0, 0, 40]", "[0, 0, 0]"))
        add("deep_nesting", "[" * 100000 + "]" * 100000)
        add("not_an_object", "[1, 2, 3]")
        add("bom_then_valid", "\ufeff" + text, "accept")
    elif kind == "distances":
        text = raw.decode()
        add("distance_1e300", text.replace(",10", ",1e300"))
        add("distance_nan", text.replace(",10", ",nan"))
        add("distance_negative", text.replace(",10", ",-3"))
        add("header_only", text.split("\n")[0] + "\n")
    elif kind == "seq":
        header_end = raw.index(b"ElementDataFile")
        header = raw[:header_end].decode()
        pixels = raw[header_end:]
        key = re.search(r"Seq_Frame0000_ProbeToTrackerTransform = ([^\n]*)", header)
        matrix = key.group(1).split()

        def with_matrix(numbers):
            line = "Seq_Frame0000_ProbeToTrackerTransform = " + " ".join(numbers)
            return replace_once(header, key.group(0), line).encode() + pixels
        m = list(matrix)
        m[3] = "1e300"
        add("pose_translation_1e300", with_matrix(m), commands=ALL)
        m = list(matrix)
        m[7] = "-11000"
        add("pose_translation_11m", with_matrix(m))
        m = list(matrix)
        m[0] = "nan"
        add("pose_nan", with_matrix(m))
        m = list(matrix)
        m[12:16] = ["5", "5", "5", "5"]
        add("pose_bottom_row_5555", with_matrix(m))
        add("pose_all_zero_ok", with_matrix(["0"] * 16))
        m = list(matrix)
        for i in (0, 1, 2, 4, 5, 6, 8, 9, 10):
            m[i] = str(float(m[i]) * 3)
        add("pose_scaled_rotation", with_matrix(m))
        add("pose_15_numbers", with_matrix(matrix[:15]))
        dims = r"DimSize = (\d+) (\d+) (\d+)"
        add("dimsize_billion_frames",
            re.sub(dims, r"DimSize = \1 \2 1000000000", header).encode() + pixels)
        add("dimsize_huge_image",
            re.sub(dims, r"DimSize = 70000 70000 \3", header).encode() + pixels)
        add("pixels_cut_short", raw[: len(raw) - 1000])
        add("header_without_data_line", header.encode())
        add("element_type_float", header.replace("MET_UCHAR", "MET_FLOAT").encode() + pixels)
        add("bom_then_valid", b"\xef\xbb\xbf" + raw, "accept")
        # A .mhd whose data file is endless or blocking: the data file is an input too.
        with open(clean["mhd"], "rb") as f:
            mhd = f.read().decode()
        data_line = re.search(r"ElementDataFile = ([^\n]*)", mhd).group(0)
        fifo = os.path.join(folder, "data_fifo.raw")
        os.mkfifo(fifo)
        for name, target in (("mhd_data_dev_zero", "/dev/zero"), ("mhd_data_fifo", fifo),
                             ("mhd_data_directory", folder), ("mhd_data_absent", "absent.raw")):
            path = os.path.join(folder, name + ".igs.mhd")
            write(path, mhd.replace(data_line, "ElementDataFile = " + target))
            made[name] = (path, "refuse", None, ALL)
    return made


# --- cases ----------------------------------------------------------------------------------

def unchanged(path, digest):
    def check():
        with open(path, "rb") as f:
            return None if hashlib.sha256(f.read()).hexdigest() == digest else path + " was changed"
    return check


def absent(path):
    return lambda: None if not os.path.exists(path) else path + " was written by a failing command"


def digest_of(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def output_cases(clean, work):
    """Outputs over inputs, and failing commands that must write nothing."""
    folder = os.path.join(work, "outputs")
    os.makedirs(folder)
    cases = []
    seq = os.path.join(folder, "S.igs.mha")
    shutil.copy(clean["seq"], seq)
    link = os.path.join(folder, "link.csv")
    os.symlink(seq, link)
    seq_digest = digest_of(seq)
    cases.append(Case("output/detect-lines_out_is_its_input",
                      ["detect-lines", seq, "--roi", "0,0,64,48", "--out", seq],
                      names=seq, check=unchanged(seq, seq_digest)))
    cases.append(Case("output/detect-lines_out_is_a_link_to_its_input",
                      ["detect-lines", seq, "--roi", "0,0,64,48", "--out", link],
                      names=link, check=unchanged(seq, seq_digest)))
    cal = os.path.join(folder, "cal.xml")
    shutil.copy(clean["igstk"], cal)
    cases.append(Case("output/convert_out_is_its_input",
                      ["convert", cal, "--to", "igstk", "--out", cal],
                      names=cal, check=unchanged(cal, digest_of(cal))))
    points = os.path.join(folder, "P.csv")
    shutil.copy(clean["points"], points)
    cases.append(Case("output/evaluate_html_over_its_points",
                      ["evaluate", "reconstruction", "--calibration", clean["igstk"],
                       "--points", points, "--html", points],
                      names=points, check=unchanged(points, digest_of(points))))
    bad_points = write(os.path.join(folder, "bad.csv"), csv_cell(points_csv(), "u", 0, "1e300"))
    html = os.path.join(folder, "report.html")
    cases.append(Case("output/evaluate_failing_writes_no_html",
                      ["evaluate", "reconstruction", "--calibration", clean["igstk"],
                       "--points", bad_points, "--html", html],
                      names=bad_points, check=absent(html)))
    return cases


def build_cases(clean, work):
    out = os.path.join(work, "out")
    os.makedirs(out)
    cases = []
    commands = slots(clean, out)
    for kind, readers in commands.items():
        generic = generic_inputs(kind, clean, work)
        inputs = {name: (path, "refuse", None, ALL if name in EVERY_COMMAND else None)
                  for name, path in generic.items()}
        inputs.update(specific_inputs(kind, clean, work))
        for input_name, (path, expect, shows, which) in sorted(inputs.items()):
            if expect == "accept":
                # Accepted inputs: `info` describes them as the clean file, or shows `shows`.
                if readers[0][0] == "info":
                    cases.append(Case("%s/%s/info" % (kind, input_name), ["info", path], "accept",
                                      shows=shows))
                continue
            # Every command for the inputs the issue names and the endless ones; else the first
            # (the reader is the same, the time is not).
            names = [r[0] for r in readers] if which == ALL else which or [readers[0][0]]
            chosen = [r for r in readers if r[0] in names]
            for command, argv in chosen:
                cases.append(Case("%s/%s/%s" % (kind, input_name, command), argv(path), names=path))
    return cases + output_cases(clean, work)


def description(stdout, path):
    """The description without the line naming the file, and the file's name elsewhere (a
    straightening warning names it) replaced by FILE."""
    return [line.replace(path, "FILE") for line in stdout.decode().splitlines()
            if not line.startswith("file: ")]


def judge(case, uscal, work, clean_descriptions):
    code, out, err, wall, cpu = run(uscal, case.argv, work)
    lines = err.decode(errors="replace").splitlines()
    problems = []
    if cpu > TIME_LIMIT_S:
        problems.append("took %.1f s of CPU" % cpu)
    if code == "timeout":
        problems.append("still running after %.0f s" % HANG_LIMIT_S)
    if case.expect == "refuse":
        if code != EXIT_BAD_INPUT:
            problems.append("exit %s, not 2" % code)
        if len(lines) != 1:
            problems.append("%d lines on stderr" % len(lines))
        elif case.names and case.names not in lines[0]:
            problems.append("the message does not name " + case.names)
    else:
        if code != 0:
            problems.append("exit %s, not 0" % code)
        kind = case.name.split("/")[0]
        if case.shows is not None:
            if code == 0 and case.shows not in out.decode(errors="replace"):
                problems.append("info does not show " + case.shows)
        elif code == 0 and description(out, case.argv[1]) != clean_descriptions.get(kind):
            problems.append("described unlike the clean file")
    if case.check:
        problem = case.check()
        if problem:
            problems.append(problem)
    return problems, lines, wall, cpu


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    uscal = os.path.abspath(sys.argv[1])
    keep = "--keep" in sys.argv
    work = tempfile.mkdtemp(prefix="uscal-hostile-")
    try:
        clean = make_clean_files(uscal, work)
        clean_descriptions = {}
        for kind in ("seq", "points", "lines", "igstk", "plus", "tfm", "phantom"):
            _, out, _, _, _ = run(uscal, ["info", clean[kind]], work)
            clean_descriptions[kind] = description(out, clean[kind])
        cases = build_cases(clean, work)
        unclean = 0
        max_wall = max_cpu = 0.0
        for case in cases:
            problems, lines, wall, cpu = judge(case, uscal, work, clean_descriptions)
            max_wall, max_cpu = max(max_wall, wall), max(max_cpu, cpu)
            if "--list" in sys.argv:
                print("%-70s %s" % (case.name, lines[0] if lines else ""))
            if problems:
                unclean += 1
                print("UNCLEAN %s: %s | uscal %s | stderr: %s" %
                      (case.name, "; ".join(problems), " ".join(case.argv), " / ".join(lines[:3])))
        refused = sum(1 for c in cases if c.expect == "refuse")
        print("hostile inputs: %d cases (%d refused, %d accepted), clean %d, unclean %d; "
              "slowest %.2f s wall, %.2f s CPU" % (len(cases), refused, len(cases) - refused,
                                                  len(cases) - unclean, unclean, max_wall, max_cpu))
        print("%d passed, %d failed" % (len(cases) - unclean, unclean))
        return 1 if unclean else 0
    finally:
        if keep:
            print("kept " + work)
        else:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
