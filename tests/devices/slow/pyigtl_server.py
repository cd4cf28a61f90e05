"""An OpenIGTLink server written with pyigtl (an implementation independent of the C++
library), for uscal's device tests. Serves on 127.0.0.1 only, on an ephemeral port printed as
"PORT <n>" on stdout, and ends by itself.

Frame i is a TRANSFORM "ProbeToTracker" followed by an IMAGE "Image", both stamped
1000 + i * interval. The pose and the pixels follow the same patterns as
tests/devices/igtl_test_server.cpp (PatternPose, PatternImage), so the test can check them.

usage: pyigtl_server.py FRAMES INTERVAL_S [--kill-after K] [--header-version V]
  --kill-after K      SIGKILL this process right after frame K-1 (a server that dies)
  --header-version V  1 (default) or 2 (extended header with TransformStatus metadata)
"""
import argparse
import os
import signal
import sys
import time

import numpy as np
import pyigtl

WIDTH, HEIGHT = 48, 32


def pattern_pose(index):
    axis = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
    angle = 0.05 * index
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    rotation = np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = [10 + index, -20 + 0.5 * index, 300 - 2 * index]
    return pose


def pattern_image(seed):
    y, x = np.mgrid[0:HEIGHT, 0:WIDTH]
    return ((x * 7 + y * 13 + seed * 31) % 256).astype(np.uint8)[np.newaxis, :, :]


def send(server, message):
    """Queues the message and waits until it is on the wire; False when the client has gone
    (pyigtl's own wait=True would wait forever then)."""
    server.send_message(message, wait=False)
    deadline = time.time() + 5
    while time.time() < deadline and server.is_connected():
        with server.lock_outgoing_messages:
            if not server.outgoing_messages:
                return True
        time.sleep(0.001)
    return False


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("frames", type=int)
    parser.add_argument("interval", type=float)
    parser.add_argument("--kill-after", type=int, default=0)
    parser.add_argument("--header-version", type=int, default=1)
    args = parser.parse_args()

    server = pyigtl.OpenIGTLinkServer(port=0, local_server=True)
    print("PORT", server.server_address[1], flush=True)
    deadline = time.time() + 20
    while not server.is_connected():
        if time.time() > deadline:
            sys.exit("no client connected within 20 s")
        time.sleep(0.01)
    # The client greets first (a STATUS message, which pyigtl does not parse, so it cannot be
    # waited for: a wait would keep the server silent past the client's read timeout); give
    # it time to start recording.
    time.sleep(1.0)
    for i in range(args.frames):
        stamp = 1000 + i * args.interval
        transform = pyigtl.TransformMessage(pattern_pose(i), device_name="ProbeToTracker", timestamp=stamp)
        image = pyigtl.ImageMessage(pattern_image(i), device_name="Image", timestamp=stamp)
        if args.header_version == 2:
            for message in (transform, image):
                message.header_version = 2
            transform.metadata = {"TransformStatus": "OK"}
        if not (send(server, transform) and send(server, image)):
            break
        if args.kill_after and i + 1 == args.kill_after:
            time.sleep(0.2)  # let the kernel hand the bytes over, then die without a goodbye
            os.kill(os.getpid(), signal.SIGKILL)
        time.sleep(args.interval)
    # Stay up a little for a client still reading, then stop.
    deadline = time.time() + 2
    while server.is_connected() and time.time() < deadline:
        time.sleep(0.05)
    server.stop()


if __name__ == "__main__":
    main()
