#!/usr/bin/python3
"""Write the meshes of the paper's flume rebuilt from meshes (input/flume_2d_mesh.yaml):
input/meshes/flume_seawall.obj and input/meshes/flume_structure.obj.

usage: scripts/make_flume_meshes.py [-d input/meshes]

Why: input/flume_2d.yaml builds its seawall, apron and structure from boxes. The mesh scene
builds the same flume from closed surfaces, the way a user's own seawall (a recurved crest, a
sloping apron, a stepped structure) goes in: draw its profile in the x-z plane, extrude it along
y, and a 2D scene takes the cut by the plane y = cut_y (docs/scene.md, "In 2D: the cut of a
mesh"). Built from the boxes' own numbers, the two scenes generate the same particles
(tests/validation/check_flume_mesh.py checks that, and the structure's force).

What: each mesh is a profile polygon in the x-z plane extruded over y in [-0.05, 0.05] m (mid-plane
y = 0, cut_y's default): the side faces two triangles per profile edge, the end caps the
profile's ear-clipping triangulation; shared vertices, outward normals, a closed manifold
surface (every edge borders exactly two triangles, each direction once: checked here), which is
what the mesh reader needs. Coordinates in metres in the part's own frame (the profile's lower
left corner at x = 0, z = 0); the scene places it with translate:
* flume_seawall.obj: the seawall and the apron behind it as one block, 2.0 m long (x) and
  0.46 m high (z): the seawall's face at x = 0, its crest and the apron at z = 0.46 m;
  translate [14.0, 0] puts it on the box scene's solid [14, 16] x [0, 0.46].
* flume_structure.obj: the structure, 0.05 m long (x) and 0.035 m high (z) but for its back
  and top faces, drawn HALF_OPEN = 1 um inside; translate [14.5, 0.46] puts it on the apron, its
  front face 0.5 m behind the seawall (the box scene's body centred (14.525, 0.4775)). Why the
  micrometre: a box body holds the lattice points in [min, max), half-open; a mesh holds the
  points inside or on its surface. On faces half a spacing off the lattice points the two agree,
  but the structure's are not at every spacing: at l0 = 0.01 m (the paper's) its top z = 0.495 m
  is a row of lattice points, at 0.02 m its back x = 14.55 m a column. A mesh of the full 0.035 m
  takes that row, 4 rows (20 particles, 4.6 kg) where the box has 3 (15, 3.45 kg), a different
  structure. Drawn 1 um short on its far faces the mesh is the half-open box, particle for
  particle, at every spacing the box flume accepts (l0 = 0.02 m / n: its solid's faces must be
  multiples of l0) down to 4 um: there a lattice point lies on a far face or at least l0/4 from
  it (0.005, 0.01 and 0.02 m are checked). A shape of one's own needs no such care: its
  particles are the lattice points inside it.
Each part's cross-section area and volume are printed (the profile's area times 0.1 m).
A recurved crest is another entry of PARTS (any simple polygon, counter-clockwise in x-z).
"""
import argparse
import collections
import os

Y0, Y1 = -0.05, 0.05  # m, the extrusion; the 2D scene cuts at the mid-plane y = 0
HALF_OPEN = 1e-6  # m, the structure's back and top faces inside the box body's [min, max) (docstring)

PARTS = {
    "flume_seawall.obj": ("seawall and apron (one block): 2.0 m long, 0.46 m high",
                          [(0.0, 0.0), (2.0, 0.0), (2.0, 0.46), (0.0, 0.46)]),
    "flume_structure.obj": ("structure on the apron: 0.05 m long, 0.035 m high, its back and top faces 1 um "
                            "inside (the box body's half-open [min, max))",
                            [(0.0, 0.0), (0.05 - HALF_OPEN, 0.0), (0.05 - HALF_OPEN, 0.035 - HALF_OPEN),
                             (0.0, 0.035 - HALF_OPEN)]),
}


def area(poly):
    """Signed area of a polygon in the x-z plane (positive counter-clockwise)."""
    return 0.5 * sum(x0 * z1 - x1 * z0 for (x0, z0), (x1, z1) in zip(poly, poly[1:] + poly[:1]))


def ear_clip(poly):
    """Triangles (index triples, counter-clockwise) of a simple counter-clockwise polygon."""
    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    left, tris = list(range(len(poly))), []
    while len(left) > 3:
        for n in range(len(left)):
            i, j, k = left[n - 1], left[n], left[(n + 1) % len(left)]
            a, b, c = poly[i], poly[j], poly[k]
            if cross(a, b, c) <= 0:
                continue  # a reflex (or straight) corner is no ear
            if any(cross(a, b, poly[m]) >= 0 and cross(b, c, poly[m]) >= 0 and cross(c, a, poly[m]) >= 0
                   for m in left if m not in (i, j, k)):
                continue  # another vertex inside the ear
            tris.append((i, j, k))
            left.pop(n)
            break
        else:
            raise SystemExit("the profile is not a simple polygon (no ear left to clip)")
    tris.append(tuple(left))
    return tris


def prism(poly):
    """Vertices (x, y, z) and triangles (0-based) of the profile extruded over y in [Y0, Y1]."""
    if area(poly) <= 0:
        raise SystemExit("a profile must be counter-clockwise in the x-z plane (x right, z up)")
    n = len(poly)
    verts = [(x, Y0, z) for x, z in poly] + [(x, Y1, z) for x, z in poly]
    faces = []
    # Looking along +y at the x-z plane (x right, z up) the outward normal of the y = Y0 cap,
    # -y, points at the viewer: the profile's counter-clockwise order, seen from outside, is
    # reversed in the right-handed (x, y, z) frame. So the Y0 cap takes the triangles as
    # clipped and the Y1 cap reversed; the side faces go round with the profile.
    for a, b, c in ear_clip(poly):
        faces += [(a, b, c), (n + a, n + c, n + b)]
    for i in range(n):
        j = (i + 1) % n
        faces += [(i, n + i, n + j), (i, n + j, j)]
    return verts, faces


def volume(verts, faces):
    v = 0.0
    for a, b, c in faces:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = verts[a], verts[b], verts[c]
        v += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6
    return v


def check_closed(faces):
    directed = collections.Counter()
    for f in faces:
        for a, b in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0])):
            directed[(a, b)] += 1
    bad = [e for e, k in directed.items() if k != 1 or directed.get((e[1], e[0])) != 1]
    if bad:
        raise SystemExit(f"the surface is not closed, manifold and consistently oriented: {len(bad)} edges "
                         "do not border exactly two triangles, once in each direction")


def main():
    ap = argparse.ArgumentParser()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("-d", default=os.path.join(root, "input", "meshes"), help="output directory")
    args = ap.parse_args()
    os.makedirs(args.d, exist_ok=True)
    for name, (what, poly) in PARTS.items():
        verts, faces = prism(poly)
        check_closed(faces)
        vol, cut = volume(verts, faces), area(poly)
        expect = cut * (Y1 - Y0)
        if abs(vol - expect) > 1e-12 * max(1.0, expect):
            raise SystemExit(f"{name}: volume {vol} is not the profile's area times the depth ({expect}): "
                             "the normals are not outward")
        path = os.path.join(args.d, name)
        with open(path, "w") as f:
            f.write(f"# {what} (scripts/make_flume_meshes.py), input/flume_2d_mesh.yaml\n")
            f.write(f"# profile in x-z extruded over y [{Y0}, {Y1}] m: cross-section {cut:.6g} m^2, "
                    f"volume {vol:.6g} m^3; placed with translate\n")
            for x, y, z in verts:
                f.write(f"v {x:.9g} {y:.9g} {z:.9g}\n")
            for a, b, c in faces:
                f.write(f"f {a + 1} {b + 1} {c + 1}\n")
        print(f"wrote {path}: {len(verts)} vertices, {len(faces)} triangles, cross-section {cut:.6g} m^2, "
              f"volume {vol:.6g} m^3")


main()
