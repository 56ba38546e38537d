#!/usr/bin/env python3
"""Writes teeth.obj and tongue.obj, the simple mouth parts of the MakeHuman sample avatar.

The MakeHuman mesh has a shallow closed mouth pocket and no teeth or tongue; these stand in
its opening so that an open mouth does not look empty. Metres, Y up, facing +z, placed
between the inside of the lips (z ~ 0.142) and the back of the pocket (z ~ 0.134).
Run from this folder: python3 make_mouth_parts.py
"""
import math

def arch(x, front_z, depth):
    """The dental arch: a parabola that curves back toward the corners."""
    return front_z - depth * (x / 0.021) ** 2

def write_teeth(out, name, top, bottom, front_z, vertex_base):
    """A row of rounded blocks along the arch, from the midline out to the canines."""
    lines, count = [f"o {name}\n"], 0
    widths = [0.0042, 0.0036, 0.0034, 0.0032, 0.0030]  # incisors to premolars
    faces = []
    for side in (-1, 1):
        x0 = 0.0
        for w in widths:
            x1 = x0 + w
            gap = 0.00025
            xa, xb = side * (x0 + gap), side * (x1 - gap)
            za, zb = arch(abs(xa), front_z, 0.009), arch(abs(xb), front_z, 0.009)
            thick = 0.0032
            # 8 corners of a block following the arch; the biting edge slightly rounded.
            corners = []
            for (x, z) in ((xa, za), (xb, zb)):
                for y in (top, bottom):
                    corners.append((x, y, z))
                    corners.append((x, y, z - thick))
            base = vertex_base + count + 1  # OBJ counts from 1
            for c in corners:
                lines.append("v %.5f %.5f %.5f\n" % c)
            count += 8
            # indices: (x,y,front)=0,(x,y,back)=1 for each (x in a,b) and (y in top,bottom)
            a_t_f, a_t_b, a_b_f, a_b_b, b_t_f, b_t_b, b_b_f, b_b_b = [base + i for i in range(8)]
            quads = [(a_t_f, a_b_f, b_b_f, b_t_f),  # front
                     (a_t_b, b_t_b, b_b_b, a_b_b),  # back
                     (a_t_f, b_t_f, b_t_b, a_t_b),  # top
                     (a_b_f, a_b_b, b_b_b, b_b_f),  # bottom
                     (a_t_f, a_t_b, a_b_b, a_b_f),  # side a
                     (b_t_f, b_b_f, b_b_b, b_t_b)]  # side b
            if side < 0:
                quads = [tuple(reversed(q)) for q in quads]
            faces += quads
            x0 = x1
    for q in faces:
        lines.append("f %d %d %d %d\n" % q)
    out.writelines(lines)
    return count

def write_tongue(out, center, radii, rings=8, segments=16):
    lines = ["o tongue\n"]
    verts = []
    for i in range(rings + 1):
        phi = math.pi * i / rings
        for j in range(segments):
            theta = 2 * math.pi * j / segments
            verts.append((center[0] + radii[0] * math.sin(phi) * math.cos(theta),
                          center[1] + radii[1] * math.cos(phi),
                          center[2] + radii[2] * math.sin(phi) * math.sin(theta)))
    for v in verts:
        lines.append("v %.5f %.5f %.5f\n" % v)
    for i in range(rings):
        for j in range(segments):
            a = i * segments + j + 1
            b = i * segments + (j + 1) % segments + 1
            c = a + segments
            d = b + segments
            lines.append("f %d %d %d %d\n" % (a, b, d, c))
    out.writelines(lines)

with open("teeth.obj", "w") as f:
    f.write("# Upper and lower teeth of the MakeHuman sample (authored, see make_mouth_parts.py)\n")
    # At rest both rows keep clear of the hairline gap between the closed lips (y ~ 1.4866),
    # so a closed mouth shows no teeth; the jaw lowers the upper row into view as it opens
    # (muscles.xml) and turns the lower row with the chin.
    n = write_teeth(f, "teeth_upper", 1.4975, 1.4874, 0.1398, 0)
    write_teeth(f, "teeth_lower", 1.4856, 1.4770, 0.1362, n)
with open("tongue.obj", "w") as f:
    f.write("# Tongue of the MakeHuman sample (authored, see make_mouth_parts.py)\n")
    write_tongue(f, (0.0, 1.4785, 0.1320), (0.0150, 0.0035, 0.0060))
