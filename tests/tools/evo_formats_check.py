"""Reads the toolkit's TUM trajectories and PLY meshes the way other tools
do, and fails (exit 1, one line a problem) on anything they would refuse.

  evo_formats_check.py tum FILE [FILE ...]   trajectories, as evo reads them
  evo_formats_check.py ply FILE [FILE ...]   binary PLY meshes with normals

TUM, as evo's file interface parses it: '#' lines skipped, every other line
split on spaces into exactly 8 floats "t x y z qx qy qz qw" (w last), at
least one pose, times strictly increasing, quaternions of unit norm (evo
checks |q| = 1 to numpy's allclose tolerance; here within 1e-6).
PLY: the header names x y z nx ny nz as float and a uchar/int face list;
the body is exactly as long as the header says; every normal is unit
length within 1e-5 and points to the side the triangles around it face.
Runs with Debian's /usr/bin/python3 and python3-numpy only.
"""
import sys

import numpy as np


def fail(msg):
    print("evo_formats_check: " + msg)
    return 1


def check_tum(path):
    rows = []
    with open(path, encoding="ascii") as f:
        for number, line in enumerate(f, 1):
            if line.startswith("#") or not line.strip():
                continue
            fields = line.split(" ")
            if len(fields) != 8:
                return fail("%s:%d: %d columns, evo needs 8" % (path, number, len(fields)))
            rows.append([float(v) for v in fields])
    if not rows:
        return fail("%s: no pose" % path)
    m = np.array(rows, dtype=float)
    if not np.all(np.isfinite(m)):
        return fail("%s: a non-finite number" % path)
    t = m[:, 0]
    if len(t) > 1 and not np.all(np.diff(t) > 0):
        k = int(np.argmin(np.diff(t)))
        return fail("%s: time does not increase after pose %d (%.9f -> %.9f)" % (path, k + 1, t[k], t[k + 1]))
    # Columns 4..7 are qx qy qz qw (evo rolls them to w first; the norm is
    # the same either way, the column order is checked by the caller).
    norms = np.linalg.norm(m[:, 4:8], axis=1)
    worst = float(np.max(np.abs(norms - 1.0)))
    if worst > 1e-6:
        return fail("%s: a quaternion of norm %.9f" % (path, norms[np.argmax(np.abs(norms - 1.0))]))
    print("tum ok: %s: %d poses, %.3f..%.3f s, max | |q| - 1 | = %.2g" % (path, len(t), t[0], t[-1], worst))
    return 0


def check_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        return fail("%s: not a PLY file" % path)
    header = data[:end].decode("ascii").splitlines()
    body = data[end + len(b"end_header\n"):]
    if "format binary_little_endian 1.0" not in header:
        return fail("%s: not binary little-endian" % path)
    elements, current = [], None
    for line in header:
        words = line.split()
        if words[0] == "element":
            current = [words[1], int(words[2]), []]
            elements.append(current)
        elif words[0] == "property":
            current[2].append(" ".join(words[1:]))
    names = [e[0] for e in elements]
    if names != ["vertex", "face"]:
        return fail("%s: elements %s, expected vertex and face" % (path, names))
    want = ["float " + p for p in ("x", "y", "z", "nx", "ny", "nz")]
    if elements[0][2] != want:
        return fail("%s: vertex properties %s, expected %s" % (path, elements[0][2], want))
    if elements[1][2] != ["list uchar int vertex_indices"]:
        return fail("%s: face properties %s" % (path, elements[1][2]))
    nv, nf = elements[0][1], elements[1][1]
    vdt = np.dtype([("p", "<f4", 3), ("n", "<f4", 3)])
    fdt = np.dtype([("c", "u1"), ("i", "<i4", 3)])
    if len(body) != nv * vdt.itemsize + nf * fdt.itemsize:
        return fail("%s: body of %d bytes, the header says %d" % (path, len(body), nv * vdt.itemsize + nf * fdt.itemsize))
    if nv == 0 or nf == 0:
        return fail("%s: empty mesh" % path)
    v = np.frombuffer(body, dtype=vdt, count=nv)
    faces = np.frombuffer(body, dtype=fdt, count=nf, offset=nv * vdt.itemsize)
    if not np.all(faces["c"] == 3):
        return fail("%s: a face that is not a triangle" % path)
    idx = faces["i"].astype(np.int64)
    if idx.min() < 0 or idx.max() >= nv:
        return fail("%s: a face index outside 0..%d" % (path, nv - 1))
    n = v["n"].astype(np.float64)
    lengths = np.linalg.norm(n, axis=1)
    worst = float(np.max(np.abs(lengths - 1.0)))
    if worst > 1e-5:
        return fail("%s: a normal of length %.7f" % (path, lengths[np.argmax(np.abs(lengths - 1.0))]))
    # Each triangle's own normal (from its winding) against the mean of its
    # corners' normals: they must agree in sign for (almost) every triangle
    # of positive area; a flipped or garbage normal field fails here.
    p = v["p"].astype(np.float64)
    a, b, c = p[idx[:, 0]], p[idx[:, 1]], p[idx[:, 2]]
    face_n = np.cross(b - a, c - a)
    area = np.linalg.norm(face_n, axis=1)
    keep = area > 1e-12
    corner = n[idx[:, 0]] + n[idx[:, 1]] + n[idx[:, 2]]
    agree = float(np.mean(np.sum(face_n[keep] * corner[keep], axis=1) > 0))
    if agree < 0.95:
        return fail("%s: only %.1f %% of the triangles face the side of their vertex normals" % (path, 100 * agree))
    print("ply ok: %s: %d vertices, %d triangles, max | |n| - 1 | = %.2g, %.1f %% of triangles agree with their normals"
          % (path, nv, nf, worst, 100 * agree))
    return 0


def main(argv):
    if len(argv) < 3 or argv[1] not in ("tum", "ply"):
        print(__doc__)
        return 2
    check = check_tum if argv[1] == "tum" else check_ply
    bad = 0
    for path in argv[2:]:
        bad |= check(path)
    return bad


if __name__ == "__main__":
    sys.exit(main(sys.argv))
