"""Counts the frames on one interface, and those holding a marker in clear, until SIGINT/SIGTERM or SECONDS.

    count_marker_frames.py IFNAME SECONDS MARKER   (root; run inside the host's network namespace)

IFNAME "not-lo" captures on every interface of the namespace but loopback. Prints "capturing on IFNAME" once the
socket is open and "frames N with-marker M" at the end (with "marker-on NAME" for each interface that had one).
The multi-host tests use it to see whether a message's text crosses a host's link readable (plain DDS) or not
(DDS Security), and, with the marker "RTPS", that no DDS message leaves the machine's own loopback.
"""
import signal
import socket
import sys
import time


def main():
    ifname, seconds, marker = sys.argv[1], float(sys.argv[2]), sys.argv[3].encode()
    sock = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
    if ifname != "not-lo":
        sock.bind((ifname, 0))
    sock.settimeout(0.2)
    stop = []
    for s in (signal.SIGINT, signal.SIGTERM):
        signal.signal(s, lambda *_: stop.append(True))
    print(f"capturing on {ifname}", flush=True)
    frames = hits = 0
    marked_on = set()
    end = time.monotonic() + seconds
    while not stop and time.monotonic() < end:
        try:
            data, address = sock.recvfrom(65535)
        except (socket.timeout, InterruptedError):
            continue
        if address[0] == "lo" and ifname == "not-lo":
            continue
        frames += 1
        if marker in data:
            hits += 1
            marked_on.add(address[0])
    for name in sorted(marked_on):
        print(f"marker-on {name}", flush=True)
    print(f"frames {frames} with-marker {hits}", flush=True)


if __name__ == "__main__":
    main()
