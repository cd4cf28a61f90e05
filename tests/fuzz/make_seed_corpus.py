#!/usr/bin/env python3
"""Writes small valid seed inputs for the fuzz targets (docs/fuzzing.md) into OUT/<target>/.

Usage: make_seed_corpus.py OUT
Deterministic: the same files every run (no randomness), each a few hundred bytes, so that
libFuzzer mutates structure rather than bulk pixels.
"""
import os
import struct
import sys
import zlib


def write(path, data):
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def metafile(width, height, frames, compressed, orientation="MF", extra=""):
    header = ["ObjectType = Image", "NDims = 3", "BinaryData = True",
              "CompressedData = " + ("True" if compressed else "False")]
    pixels = bytes((i * 7) % 256 for i in range(width * height * frames))
    body = zlib.compress(pixels) if compressed and width else pixels
    if compressed and width:
        header.append("CompressedDataSize = %d" % len(body))
    header += ["DimSize = %d %d %d   " % (width, height, frames), "ElementType = MET_UCHAR",
               "UltrasoundImageOrientation = " + orientation]
    for i in range(frames):
        p = "Seq_Frame%04d_" % i
        header += [p + "FrameNumber = %d" % (100 + i),
                   p + "ProbeToTrackerTransform = 1 0 0 %d 0 1 0 2 0 0 1 -3.5e-005 0 0 0 1" % i,
                   p + "ProbeToTrackerTransformStatus = " + ("OK" if i % 2 == 0 else "INVALID"),
                   p + "Timestamp = %.6f" % (10 + i / 11.5), p + "ImageStatus = OK"]
    header += [l for l in extra.split("\n") if l]
    header.append("ElementDataFile = LOCAL")
    return ("\n".join(header) + "\n").encode() + body


def crc64(data):
    """OpenIGTLink's CRC (ECMA-182 polynomial, not reflected, no final xor)."""
    crc = 0
    for byte in data:
        crc ^= byte << 56
        for _ in range(8):
            crc = ((crc << 1) ^ 0x42F0E1EBA9EA3693) if crc & (1 << 63) else crc << 1
            crc &= (1 << 64) - 1
    return crc


def igtl(kind, device, content, version=1, metadata=None):
    """One OpenIGTLink message; version 2 wraps the content in an extended header and
    metadata."""
    body = content
    if version >= 2:
        keys = b"".join(struct.pack(">HHI", len(k), 3, len(v)) for k, v in (metadata or {}).items())
        meta_header = struct.pack(">H", len(metadata or {})) + keys
        meta_body = b"".join(k + v for k, v in (metadata or {}).items())
        extended = struct.pack(">HHII", 12, len(meta_header), len(meta_body), 1)
        body = extended + content + meta_header + meta_body
    stamp = (1000 << 32) | 1 << 31  # 1000.5 s
    return struct.pack(">H12s20sQQQ", version, kind, device, stamp, len(body), crc64(body)) + body


def igtl_matrix(tx):
    return struct.pack(">12f", 1, 0, 0, 0, 1, 0, 0, 0, 1, tx, 2, 3)


def igtl_seeds():
    transform = igtl(b"TRANSFORM", b"ProbeToTracker", igtl_matrix(10))
    # Version 1, grey, uint8, big-endian, RAS; 4 x 3 x 1; a matrix; the whole image.
    image_header = struct.pack(">HBBBB3H12f3H3H", 1, 1, 3, 1, 1, 4, 3, 1, *([0.1] * 12),
                               0, 0, 0, 4, 3, 1)
    image = igtl(b"IMAGE", b"Image_Reference", image_header + bytes(range(12)))
    status = igtl(b"STATUS", b"uscal", struct.pack(">HQ20s", 1, 0, b"") + b"hello\0")
    v2 = igtl(b"TRANSFORM", b"NeedleTipCalibratedT", igtl_matrix(-4), 2,
              {b"IGTL_DEVICE_NAME": b"NeedleTipCalibratedToReference", b"TransformStatus": b"OK"})
    tools = [b"ProbeToReference", b"StylusToReference"]
    tdata = igtl(b"TDATA", b"Tracker", b"".join(struct.pack(">20sBB", name, 2, 0) + igtl_matrix(i)
                                              for i, name in enumerate(tools)))
    return {"transform": transform, "image": image, "status": status, "v2_metadata": v2,
            "tdata": tdata, "stream": transform + image + status + v2 + tdata + image}


IDENTITY = ["1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0"]


def pose_columns(name):
    return [name + "_%d%d" % (r, c) for r in range(3) for c in range(4)]


def main():
    out = sys.argv[1]
    for target in ["sequence_metafile", "points_csv", "lines_csv", "phantom_json", "igstk_xml",
                   "plus_transform", "itk_tfm", "poses_csv", "distances_csv", "text_input",
                   "igtl_stream"]:
        os.makedirs(os.path.join(out, target), exist_ok=True)
    for name, message in igtl_seeds().items():
        # The first byte sets the chunk size the target feeds the rest in.
        write(os.path.join(out, "igtl_stream", name + ".bin"), b"\x07" + message)

    d = os.path.join(out, "sequence_metafile")
    write(os.path.join(d, "raw.igs.mha"), metafile(4, 3, 2, False))
    write(os.path.join(d, "compressed.igs.mha"), metafile(5, 4, 3, True, "MFA", "Kinds = domain domain list"))
    write(os.path.join(d, "tracker_only.igs.mha"), metafile(0, 0, 3, False, "XX"))
    write(os.path.join(d, "unknown_field.igs.mha"), metafile(2, 2, 1, True, "UN", "Seq_Frame0000_Note = hi"))

    d = os.path.join(out, "points_csv")
    header = ["frame", "label", "u", "v"] + pose_columns("ProbeToTracker")
    rows = [["0", "", "12.5", "40"] + ["1", "0", "0", "10", "0", "1", "0", "20", "0", "0", "1", "30"],
            ["3", "\"x, left\"", "1e2", "-2"] + ["0", "-1", "0", "5", "1", "0", "0", "6", "0", "0", "1", "7"]]
    write(os.path.join(d, "points.csv"), "\n".join(",".join(r) for r in [header] + rows) + "\n")
    full = header + pose_columns("PhantomToTracker") + ["TipInTracker_x", "TipInTracker_y", "TipInTracker_z"]
    write(os.path.join(d, "points_all_columns.csv"), "# comment\n" + ",".join(full) + "\n" +
          ",".join(["1", "y", "3", "4"] + IDENTITY * 2 + ["1", "2", "3"]) + "\n" +
          ",".join(["2", "", "3", "4"] + IDENTITY + [""] * 15) + "\n")

    d = os.path.join(out, "lines_csv")
    write(os.path.join(d, "lines.csv"), "frame,accepted,x1,y1,x2,y2,consensus,m,reason\n"
          "0,1,225,300.5,575,310.25,180,200,\n1,0,,,,,0,200,no_edges\n2,0,225,1,575,2,12,200,low_consensus\n")

    d = os.path.join(out, "phantom_json")
    write(os.path.join(d, "three_wire.json"), '{ "name": "three-wire", "units": "mm",\n  "wires": [ '
          '{"name": "x", "from": [0,0,0], "to": [100,0,0]},\n {"name": "y", "from": [0,0,0], "to": [0,100,0]},\n'
          ' {"name": "z", "from": [0,0,-1.5e2], "to": [0,0,100]} ] }\n')

    d = os.path.join(out, "igstk_xml")
    table1 = ('<?xml version="1.0" encoding="ISO-8859-1"?>\n\n<precomputed_transform>\n\n'
              '    <description>\n    US calibration - Crosswire Phantom\n    </description>\n\n'
              '    <computation_date>\n    2011 Jan 16 15:47:28\n    </computation_date>\n\n'
              '    <transformation estimation_error="0.4281934697">\n'
              '    0.1538730166      -0.0058332995      0.0013026667      -92.1328221666\n'
              '    -0.0004171231      -0.0056774548      0.9993122957      -1.3737261672\n'
              '    -0.0058393730      -0.1533074177      -0.0370572362      -33.3226485357\n'
              '    </transformation>\n\n</precomputed_transform>\n')
    write(os.path.join(d, "table1.xml"), table1)
    write(os.path.join(d, "rigid.xml"), "<precomputed_transform><description>a &amp; b</description>"
          "<computation_date>today</computation_date><transformation estimation_error='0.1'>"
          "0 0 0.7071067812 0.7071067812 1 2 3</transformation></precomputed_transform>")

    d = os.path.join(out, "plus_transform")
    write(os.path.join(d, "image_to_probe.xml"), '<?xml version="1.0" encoding="UTF-8"?>\n<CoordinateDefinitions>\n'
          '  <Transform From="Image" To="Probe"\n    Matrix="0.1 0 0 10\n 0 0.1 0 20\n 0 0 0.1 30\n 0 0 0 1"\n'
          '    Error="0.5" Date="011611_154728" />\n</CoordinateDefinitions>\n')

    d = os.path.join(out, "itk_tfm")
    write(os.path.join(d, "affine.tfm"), "#Insight Transform File V1.0\n#Transform 0\n"
          "Transform: AffineTransform_double_3_3\nParameters: 10 0 0 0 10 0 0 0 10 -5 -6 -7\n"
          "FixedParameters: 1 2 3\n")

    d = os.path.join(out, "poses_csv")
    rotated = ["0", "-1", "0", "5", "1", "0", "0", "6", "0", "0", "1", "7"]
    write(os.path.join(d, "poses.csv"), ",".join(pose_columns("ToolToTracker") + ["note"]) + "\n" +
          ",".join(IDENTITY + ["a"]) + "\n" + ",".join(rotated + ["b"]) + "\n")

    d = os.path.join(out, "distances_csv")
    write(os.path.join(d, "distances.csv"), "# known distances\nlabel_a,label_b,distance_mm\nA,B,10\nB,C,25.5\n")

    d = os.path.join(out, "text_input")
    write(os.path.join(d, "bom.txt"), b"\xef\xbb\xbfframe,label\n1,caf\xc3\xa9\n")
    write(os.path.join(d, "latin1.txt"), b"label\nZ\xfcrich\n")


if __name__ == "__main__":
    main()
