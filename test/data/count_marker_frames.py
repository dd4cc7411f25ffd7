"""Counts the frames on one interface, and those holding a marker in clear, until SIGINT/SIGTERM or SECONDS.

    count_marker_frames.py IFNAME SECONDS MARKER   (root; run inside the host's network namespace)

Prints "capturing on IFNAME" once the socket is open and "frames N with-marker M" at the end. The multi-host tests
use it to see whether a message's text crosses a host's link readable (plain DDS) or not (DDS Security).
"""
import signal
import socket
import sys
import time


def main():
    ifname, seconds, marker = sys.argv[1], float(sys.argv[2]), sys.argv[3].encode()
    sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
    sock.bind((ifname, 0))
    sock.settimeout(0.2)
    stop = []
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, lambda *_: stop.append(True))
    print(f"capturing on {ifname}", flush=True)
    frames = hits = 0
    end = time.monotonic() + seconds
    while not stop and time.monotonic() < end:
        try:
            data = sock.recv(65535)
        except (socket.timeout, InterruptedError):
            continue
        frames += 1
        if marker in data:
            hits += 1
    print(f"frames {frames} with-marker {hits}", flush=True)


if __name__ == "__main__":
    main()
