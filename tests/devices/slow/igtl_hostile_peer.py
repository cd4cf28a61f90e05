"""A faulty OpenIGTLink server for the recorder's hardening tests: raw sockets on 127.0.0.1
(an ephemeral port printed as "PORT <n>"), messages packed by pyigtl and then damaged on
purpose. Serves one client, then ends by itself (at most 30 s).

Frame i is a TRANSFORM then an IMAGE (48 x 32, the pattern of pyigtl_server.py), both stamped
1000 + i * interval, sent every interval seconds.

usage: igtl_hostile_peer.py FRAMES INTERVAL [--fault KIND:I ...] [--stall-after K]
                            [--probe-name NAME] [--image-name NAME] [--plus]
  --fault KIND:I   damage frame I's IMAGE:
                     short-body  its header declares 10 bytes fewer than it sends
                     huge-body   its header declares 60 MiB
                     bad-crc     one pixel bit flipped after the CRC was computed
                     bad-version header version 9
                     garbage     500 random bytes before the frame
                     uint16      16-bit pixels (valid, but not usable by uscal)
  --stall-after K  after frame K-1, send the first 100 bytes of an IMAGE and go silent
  --probe-name, --image-name  device names (backslash escapes such as \\x1b are decoded)
  --plus           as PLUS Server does: header version 2; the tools in one TDATA
                   (ProbeToReference, StylusToReference); a TRANSFORM with a name longer
                   than the header's 20 characters, whole in the IGTL_DEVICE_NAME metadata
"""
import argparse
import codecs
import random
import socket
import struct
import sys
import time

import numpy as np
import pyigtl
from pyigtl.messages import CRC64

from pyigtl_server import HEIGHT, WIDTH, pattern_image, pattern_pose

LONG_NAME = "NeedleTipCalibratedToReference"  # 30 characters: PLUS cuts the header's to 20


class TrackingDataMessage(pyigtl.messages.MessageBase):
    """TDATA (pyigtl has none): 70 bytes per tool, name, type 6D, the 3x4 matrix by columns."""

    def __init__(self, tools, timestamp, device_name):
        super().__init__(timestamp=timestamp, device_name=device_name)
        self._message_type = "TDATA"
        self.tools = tools
        self._valid_message = True

    def _pack_content(self):
        content = b""
        for name, matrix in self.tools:
            columns = [matrix[r, c] for c in range(3) for r in range(3)] + list(matrix[:3, 3])
            content += struct.pack("> 20s B B 12f", name.encode(), 2, 0, *columns)
        return content


def set_body_size(message, size, fix_crc=False):
    message = bytearray(message)
    message[42:50] = struct.pack("> Q", size)
    if fix_crc:
        message[50:58] = struct.pack("> Q", CRC64(bytes(message[58:58 + size])))
    return bytes(message)


def damaged(kind, image):
    body = len(image) - 58
    if kind == "short-body":
        return set_body_size(image, body - 10)
    if kind == "huge-body":
        return set_body_size(image, 60 << 20)
    if kind == "bad-crc":
        image = bytearray(image)
        image[58 + 200] ^= 0x10
        return bytes(image)
    if kind == "bad-version":
        return b"\x00\x09" + image[2:]
    if kind == "garbage":
        return bytes(random.Random(5).getrandbits(8) for _ in range(500)) + image
    sys.exit("unknown fault " + kind)


def frame_messages(args, i, faults):
    stamp = 1000 + i * args.interval
    version = 2 if args.plus else 1
    messages = []
    if args.plus:
        tools = [("ProbeToReference", pattern_pose(i)), ("StylusToReference", pattern_pose(-i))]
        tdata = TrackingDataMessage(tools, stamp, "TrackerDevice")
        needle = pyigtl.TransformMessage(pattern_pose(2 * i), device_name=LONG_NAME,
                                         timestamp=stamp)
        needle.metadata = {"IGTL_DEVICE_NAME": LONG_NAME, "TransformStatus": "OK"}
        messages += [tdata, needle]
    else:
        messages.append(pyigtl.TransformMessage(pattern_pose(i), device_name=args.probe_name,
                                                timestamp=stamp))
    pixels = pattern_image(i)
    if faults.get(i) == "uint16":
        pixels = pixels.astype(np.uint16)
    image = pyigtl.ImageMessage(pixels, device_name=args.image_name, timestamp=stamp)
    if args.plus:
        image.metadata = {"IGTL_DEVICE_NAME": args.image_name}
    messages.append(image)
    packed = []
    for message in messages:
        message.header_version = version
        packed.append(message.pack())
    if i in faults and faults[i] != "uint16":
        packed[-1] = damaged(faults[i], packed[-1])
    return packed


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("frames", type=int)
    parser.add_argument("interval", type=float)
    parser.add_argument("--fault", action="append", default=[])
    parser.add_argument("--stall-after", type=int, default=-1)
    parser.add_argument("--probe-name", default="ProbeToTracker")
    parser.add_argument("--image-name", default="Image")
    parser.add_argument("--plus", action="store_true")
    args = parser.parse_args()
    args.probe_name = codecs.decode(args.probe_name, "unicode_escape")
    args.image_name = codecs.decode(args.image_name, "unicode_escape")
    faults = {}
    for fault in args.fault:
        kind, index = fault.split(":")
        faults[int(index)] = kind

    end = time.time() + 30
    listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)
    listener.settimeout(20)
    print("PORT", listener.getsockname()[1], flush=True)
    client, _ = listener.accept()
    listener.close()  # one client: a reconnection is refused
    client.settimeout(5)
    client.recv(4096)  # the greeting
    time.sleep(0.5)  # the recorder starts recording
    try:
        for i in range(args.frames):
            if i == args.stall_after:
                image = pyigtl.ImageMessage(pattern_image(i), device_name=args.image_name,
                                            timestamp=0).pack()
                client.sendall(image[:100])
                break
            client.sendall(b"".join(frame_messages(args, i, faults)))
            time.sleep(args.interval)
        # Stay (silent) until the client hangs up or the time is over.
        client.settimeout(0.2)
        while time.time() < end:
            try:
                if not client.recv(4096):
                    break
            except socket.timeout:
                continue
    except (BrokenPipeError, ConnectionResetError):
        pass
    client.close()


if __name__ == "__main__":
    main()
