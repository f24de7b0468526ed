#!/usr/bin/env python3
"""Writes a finer copy of an assembly folder (not a test): every triangle of every OBJ split into 4 at its edge
midpoints, LEVELS times (shared midpoints: closed meshes stay closed; the shapes are unchanged), other files
copied. Makes the CAD-sized assemblies the view is measured on (docs/experiments/2026-12-22-viewer.md).

    subdivide_obj.py IN_DIR OUT_DIR LEVELS
"""
import os
import shutil
import sys


def subdivide(vertices, faces):
    mid = {}

    def m(a, b):
        key = (min(a, b), max(a, b))
        if key not in mid:
            va, vb = vertices[a], vertices[b]
            vertices.append(tuple((x + y) / 2 for x, y in zip(va, vb)))
            mid[key] = len(vertices) - 1
        return mid[key]

    out = []
    for a, b, c in faces:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return out


def main():
    src, dst, levels = sys.argv[1], sys.argv[2], int(sys.argv[3])
    os.makedirs(dst, exist_ok=True)
    for name in sorted(os.listdir(src)):
        if not name.endswith(".obj"):
            shutil.copy(os.path.join(src, name), os.path.join(dst, name))
            continue
        vertices, objects = [], []  # objects: (name, faces with global 0-based indices)
        for line in open(os.path.join(src, name)):
            f = line.split()
            if not f:
                continue
            if f[0] == "o":
                objects.append((f[1], []))
            elif f[0] == "v":
                vertices.append(tuple(float(x) for x in f[1:4]))
            elif f[0] == "f":
                if not objects:
                    objects.append(("mesh", []))
                idx = [int(x.split("/")[0]) - 1 for x in f[1:]]
                for k in range(1, len(idx) - 1):
                    objects[-1][1].append((idx[0], idx[k], idx[k + 1]))
        with open(os.path.join(dst, name), "w") as out:
            out.write(f"# {name} of {src}, subdivided {levels} times\n")
            written = 0
            for oname, faces in objects:
                local = list(vertices)
                for _ in range(levels):
                    faces = subdivide(local, faces)
                used = sorted({i for t in faces for i in t})
                remap = {v: k for k, v in enumerate(used)}
                out.write(f"o {oname}\n")
                out.writelines(f"v {local[v][0]!r} {local[v][1]!r} {local[v][2]!r}\n" for v in used)
                out.writelines(f"f {remap[a] + written + 1} {remap[b] + written + 1} {remap[c] + written + 1}\n"
                               for a, b, c in faces)
                written += len(used)
        print(name, sum(len(f) for _, f in objects) * 4 ** levels, "triangles")


if __name__ == "__main__":
    main()
