#!/usr/bin/env python3
"""Writes a copy of an OFF polygon mesh with the same geometry and connectivity in another
layout: vertices renumbered and faces reordered by a seeded permutation, and each face's
vertex list rotated by a random number of steps (its orientation is kept).

    python3 shuffle_off.py IN.off OUT.off SEED

Used to measure how much a result depends on the order of the file (the manual's
"layout dependence" entries). Comments and colours are dropped; OFF only.
"""
import random
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: shuffle_off.py IN.off OUT.off SEED")
    src, dst, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
    with open(src) as f:
        lines = [l.split('#')[0].strip() for l in f]
    lines = [l for l in lines if l]
    if not lines or not lines[0].startswith("OFF"):
        sys.exit(src + ": not an OFF file")
    head = lines[0].split()
    if len(head) >= 3:
        nv, nf, body = int(head[1]), int(head[2]), lines[1:]
    else:
        counts = lines[1].split()
        nv, nf, body = int(counts[0]), int(counts[1]), lines[2:]
    if len(body) < nv + nf:
        sys.exit(src + ": fewer lines than the header announces")
    vertices, faces = body[:nv], body[nv:nv + nf]
    rng = random.Random(seed)
    new_index = list(range(nv))
    rng.shuffle(new_index)
    out_vertices = [None] * nv
    for old, v in enumerate(vertices):
        out_vertices[new_index[old]] = " ".join(v.split()[:3])
    out_faces = []
    for face in faces:
        t = face.split()
        k = int(t[0])
        ids = [new_index[int(x)] for x in t[1:1 + k]]
        r = rng.randrange(k)
        out_faces.append(" ".join(str(x) for x in [k] + ids[r:] + ids[:r]))
    rng.shuffle(out_faces)
    with open(dst, "w") as o:
        o.write("OFF\n%d %d 0\n" % (nv, nf))
        o.write("\n".join(out_vertices) + "\n")
        o.write("\n".join(out_faces) + "\n")


if __name__ == "__main__":
    main()
