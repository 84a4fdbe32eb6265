#!/usr/bin/python3
"""Checks of an explore run folder against its ground truth, as
tests/explore/loop_test.cpp asserts them, printed as numbers:

  bench/loop_checks.py RUN_DIR [SCENE_DIR] [--radius 0.28]

- clearance: the smallest distance (m) from the base centre (path.tum) to a
  ground-truth occupied cell square of SCENE_DIR/floor.yaml (default
  RUN_DIR/scene), to compare with the robot's base radius;
- yaw rate: the largest |yaw(t + 0.5) - yaw(t)| / 0.5 over the poses of
  path.tum (yaw unwrapped, linear between poses), deg/s.
Uses Debian's python3-numpy (run with /usr/bin/python3).
"""
import re
import sys

import numpy as np


def read_pgm(path):
    data = open(path, "rb").read()
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] not in (b"\n", b""):
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    if fields[0] != b"P5":
        sys.exit("loop_checks: error: %s: not a binary PGM" % path)
    w, h = int(fields[1]), int(fields[2])
    return np.frombuffer(data[i + 1:i + 1 + w * h], dtype=np.uint8).reshape(h, w)


def occupied_centres(scene):
    text = open(scene + "/floor.yaml").read()
    value = lambda key: re.search(key + r":\s*(\S+)", text).group(1)
    res = float(value("resolution"))
    origin = [float(v) for v in
              re.search(r"origin:\s*\[([^\]]*)\]", text).group(1).split(",")[:2]]
    negate = int(value("negate")) if "negate" in text else 0
    occupied = float(value("occupied_thresh"))
    px = read_pgm(scene + "/" + value("image")).astype(float)
    p = px / 255.0 if negate else (255.0 - px) / 255.0
    rows, cols = np.nonzero(p > occupied)
    h = px.shape[0]
    x = origin[0] + (cols + 0.5) * res
    y = origin[1] + (h - 1 - rows + 0.5) * res
    return x, y, res


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if not args:
        sys.exit(__doc__)
    run = args[0]
    scene = args[1] if len(args) > 1 else run + "/scene"
    poses = np.array([[float(v) for v in line.split()[:8]]
                      for line in open(run + "/path.tum")
                      if line.strip() and not line.startswith("#")])
    cx, cy, res = occupied_centres(scene)
    best, at = np.inf, -1
    for k, (x, y) in enumerate(poses[:, 1:3]):
        near = (np.abs(cx - x) < 1.0) & (np.abs(cy - y) < 1.0)
        if not near.any():
            continue
        dx = np.maximum(np.abs(cx[near] - x) - res / 2, 0.0)
        dy = np.maximum(np.abs(cy[near] - y) - res / 2, 0.0)
        d = np.sqrt(dx * dx + dy * dy).min()
        if d < best:
            best, at = d, k
    t = poses[:, 0]
    yaw = np.unwrap(2.0 * np.arctan2(poses[:, 6], poses[:, 7]))
    inside = t + 0.5 <= t[-1]
    rate = np.abs(np.interp(t[inside] + 0.5, t, yaw) - yaw[inside]) / 0.5
    print("clearance %.3f m at pose %d (t = %.2f s); largest yaw rate over "
          "0.5 s %.1f deg/s" % (best, at, t[at], np.degrees(rate.max())))


if __name__ == "__main__":
    main()
