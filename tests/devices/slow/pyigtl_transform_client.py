"""An OpenIGTLink client written with pyigtl, for `uscal serve-calibration` tests: connects to
127.0.0.1:PORT, waits for the TRANSFORM DEVICE and prints it; then replaces CAL with NEXT
(a new calibration written over the served file), waits for the transform again and prints
it. Each wait is bounded (5 s); it ends by itself.

usage: pyigtl_transform_client.py PORT DEVICE CAL NEXT
output: one line per transform received: "<device> m00 m01 ... m33" (row by row)
"""
import os
import sys

import pyigtl


def receive(client, device):
    message = client.wait_for_message(device, timeout=5)
    if message is None:
        print("TIMEOUT", flush=True)
        sys.exit(1)
    print(message.device_name, " ".join("%.9g" % v for v in message.matrix.flatten()), flush=True)


def main():
    port, device, cal, next_cal = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]
    client = pyigtl.OpenIGTLinkClient(host="127.0.0.1", port=port)
    receive(client, device)
    os.replace(next_cal, cal)
    receive(client, device)
    client.stop()


if __name__ == "__main__":
    main()
