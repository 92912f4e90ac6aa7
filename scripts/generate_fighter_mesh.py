#!/usr/bin/env python3
"""Generates fighter.obj: a low-poly single-engine fighter (F-16-like proportions).

Body axes (aerospace convention): x forward (nose at +x), y right (starboard), z down.
Origin at the nominal centre of gravity; units are metres. Every part is a closed
polyhedron; faces are wound counter-clockwise seen from outside (outward normals).
Groups (g ...) name the parts so a renderer can colour them: fuselage, canopy,
wing, strake, htail, vfin, intake, nozzle.

Run:  python3 scripts/generate_fighter_mesh.py > resources/meshes/fighter.obj
"""
import math
import sys

verts = []
groups = {}   # name -> list of faces (tuples of 1-based vertex indices)


def v(x, y, z):
    verts.append((x, y, z))
    return len(verts)


def face(group, *idx):
    groups.setdefault(group, []).append(idx)


def loft(group, rings, close_start=None, close_end=None):
    """Joins rings (lists of vertex ids, same count, counter-clockwise seen from +x looking aft
    is NOT assumed: each ring runs right -> top -> left -> bottom seen from behind) with quads.
    close_start/close_end: an apex vertex id for a fan, or 'flat' for a planar cap."""
    n = len(rings[0])
    for a, b in zip(rings, rings[1:]):
        for i in range(n):
            j = (i + 1) % n
            face(group, a[i], a[j], b[j], b[i])
    for ring, apex, flip in ((rings[0], close_start, False), (rings[-1], close_end, True)):
        if apex is None:
            continue
        if apex == 'flat':
            cap = list(ring) if flip else list(reversed(ring))
            face(group, *cap)
            continue
        for i in range(n):
            j = (i + 1) % n
            if flip:
                face(group, ring[i], ring[j], apex)
            else:
                face(group, ring[j], ring[i], apex)


def section(x, half_w, h_top, h_bot, zc, n=12, p=2.6):
    """A rounded-box (superellipse, exponent p) cross-section at station x. Points run
    clockwise seen from the nose (+y, -z(top), -y, +z(bottom)), which with stations
    ordered nose -> tail gives outward quads in loft()."""
    ring = []
    for k in range(n):
        t = 2 * math.pi * k / n
        c, s = math.cos(t), math.sin(t)
        y = half_w * math.copysign(abs(c) ** (2 / p), c)
        h = h_top if s > 0 else h_bot
        z = zc - h * math.copysign(abs(s) ** (2 / p), s)
        ring.append(v(x, y, z))
    return ring


def fuselage():
    # (x, half width, top height, bottom height, centre z): nose cone, cockpit, centre
    # body, tapering aft body to the engine nozzle.
    stations = [
        (6.9, 0.22, 0.22, 0.20, 0.05),
        (5.8, 0.45, 0.45, 0.42, 0.05),
        (4.4, 0.70, 0.62, 0.62, 0.02),
        (2.6, 0.88, 0.72, 0.78, 0.00),
        (0.0, 1.00, 0.72, 0.80, 0.00),
        (-3.0, 0.95, 0.70, 0.72, 0.00),
        (-5.4, 0.72, 0.60, 0.58, -0.02),
        (-6.9, 0.56, 0.52, 0.52, -0.02),
    ]
    nose = v(8.3, 0.0, 0.08)
    rings = [section(*s) for s in stations]
    loft('fuselage', rings, close_start=nose, close_end=None)
    # Nozzle: a short flared ring and a recessed dark exhaust face.
    flare = section(-7.6, 0.48, 0.48, 0.48, -0.02)
    inner = section(-7.3, 0.34, 0.34, 0.34, -0.02)
    loft('nozzle', [rings[-1], flare, inner], close_end='flat')


def canopy():
    # Half ellipsoid bubble on the forward fuselage, base sunk into the skin.
    cx, ax, by, cz, zbase = 3.7, 1.9, 0.46, 0.62, -0.50
    n_around, n_up = 12, 4
    rings = []
    for i in range(n_up):
        el = (math.pi / 2) * i / n_up
        ring = []
        for k in range(n_around):
            t = 2 * math.pi * k / n_around
            x = cx + ax * math.cos(el) * math.cos(t)
            y = by * math.cos(el) * math.sin(t)
            ring.append(v(x, y, zbase - cz * math.sin(el)))
        rings.append(ring)
    top = v(cx, 0.0, zbase - cz)
    # Rings run counter-clockwise seen from above (-z): from base upwards the quads face out.
    for a, b in zip(rings, rings[1:]):
        for k in range(n_around):
            j = (k + 1) % n_around
            face('canopy', a[k], b[k], b[j], a[j])
    last = rings[-1]
    for k in range(n_around):
        j = (k + 1) % n_around
        face('canopy', last[k], top, last[j])
    face('canopy', *rings[0])


def surface(group, root, tip, axis='y', mirror=True):
    """A tapered lifting surface (wing, tail, fin) between a root and a tip section.
    root/tip: (span position, leading-edge x, trailing-edge x, max thickness, offset),
    where span position is y (axis='y', offset = z) or -z (axis='z', offset = y).
    The airfoil is a 4-point diamond with its crest at 35 % chord."""
    def airfoil(span, x_le, x_te, t, off, side):
        x_mid = x_le + 0.35 * (x_te - x_le)
        pts = [(x_le, 0.0), (x_mid, -t / 2), (x_te, 0.0), (x_mid, t / 2)]
        ids = []
        for x, d in pts:
            if axis == 'y':
                ids.append(v(x, side * span, off + d))
            else:
                ids.append(v(x, off + d, -span))
        return ids
    sides = (1, -1) if mirror else (1,)
    for side in sides:
        r = airfoil(*root, side)
        t = airfoil(*tip, side)
        # Diamond points: LE, upper (or left for a fin), TE, lower. Outward winding depends
        # on which side of the root the tip lies.
        flip = side < 0
        for i in range(4):
            j = (i + 1) % 4
            quad = (r[i], r[j], t[j], t[i])
            face(group, *(reversed(quad) if flip else quad))
        tip_cap = (t[0], t[1], t[2], t[3])
        root_cap = (r[3], r[2], r[1], r[0])
        face(group, *(reversed(tip_cap) if flip else tip_cap))
        face(group, *(reversed(root_cap) if flip else root_cap))


def intake():
    # Chin intake under the centre fuselage (open lip drawn as a dark recessed face).
    stations = [(3.0, 0.50, 0.30, 0.32, 0.95), (1.2, 0.55, 0.35, 0.35, 0.80),
                (-1.5, 0.45, 0.30, 0.25, 0.55)]
    rings = [section(*s, n=10, p=3.0) for s in stations]
    loft('intake', rings, close_start='flat', close_end='flat')


fuselage()
canopy()
intake()
# Wing: 40 deg leading-edge sweep, span 9.6 m, root inside the fuselage.
surface('wing', (0.6, 1.6, -3.4, 0.30, 0.10), (4.8, -2.0, -3.6, 0.07, 0.10))
# Leading-edge strakes blending the wing root into the forward fuselage.
surface('strake', (0.6, 4.6, 0.0, 0.10, 0.05), (1.45, 1.7, 0.6, 0.05, 0.08))
# All-moving horizontal tails with 8 deg anhedral.
surface('htail', (0.4, -4.9, -7.0, 0.14, 0.05), (3.0, -6.6, -7.6, 0.04, 0.05 + 2.6 * math.tan(math.radians(8))))
# Vertical fin on the spine (span measured upwards, -z).
surface('vfin', (0.5, -3.3, -6.7, 0.22, 0.0), (3.9, -5.9, -7.1, 0.05, 0.0), axis='z', mirror=False)

out = sys.stdout
out.write('# Spinscape low-poly fighter, generated by scripts/generate_fighter_mesh.py (do not edit).\n')
out.write('# Body axes: x forward, y right, z down; origin at the CG; metres.\n')
for x, y, z in verts:
    out.write(f'v {x:.4f} {y:.4f} {z:.4f}\n')
for name, faces in groups.items():
    out.write(f'g {name}\n')
    for f in faces:
        out.write('f ' + ' '.join(str(i) for i in f) + '\n')
