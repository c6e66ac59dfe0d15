#!/usr/bin/env python3
"""measure-noise.py — measuring stage: POV-Ray 3.7's solid noise, recovered
from values POV-Ray prints, into the tables of src/render/noise_table.inc.

Nothing here comes from POV-Ray's source: every number is read back from
`povray` evaluating `function { pattern { bozo } }` (or f_noise3d, the same
values) in the scene language and writing them with #write.  What the
measurements showed (each one re-checked by the last step of this script):

  * noise(p) = sum over the 8 corners c of p's unit cell of
        w(px - cx) w(py - cy) w(pz - cz) (V[c] + G[c] . (p - c)),
    w(t) = 1 - 3t^2 + 2|t|^3 (so a degree-4 polynomial along any line
    inside a cell, exact to 1e-15 in double precision);
  * the corners' data (V, G) take 256 distinct values: every lattice point
    with the same V has the same G;
  * which of the 256 a corner (i, j, k) gets is
        LABEL[ PERM2[ PERM1[X] ^ Y ] ^ Z ],
    X = (i + 10000) mod 4096 (and so Y, Z): period 4096 on each axis, and
    rows along z differ by an XOR of (k + 10000) — so the integer cell
    coordinates are offset by 10000 before hashing.  LABEL, PERM2 and PERM1
    are 4096-entry tables determined up to XOR relabelings, which are
    folded into them (the composition is what is measured and used).

Usage: scripts/measure-noise.py > src/render/noise_table.inc
       scripts/measure-noise.py --samples > tests/unit/noise_povray.inc
The second form writes the unit test's table (tests/unit/test_noise.c):
random points and POV-Ray's values there of bozo, granite, agate, a
gradient with turbulence and vturbulence, which the test compares with
povtrace's.  Needs `povray` on PATH; takes a few seconds.  Exit status 1 if
a check fails (the tables are then not written).
"""
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

SIZE = 4096
OFFSET = 10000  # measured: the XOR structure appears for k + OFFSET
BOZO = "function { pattern { bozo } }"


def measure(points, fn=BOZO, settings="", vector=None):
    """POV-Ray's F(x, y, z) at every point, F declared as fn; or, with
    vector (a scene-language vector expression in terms of <x,y,z> written
    P), the three components of it at every point, as tuples."""
    d = tempfile.mkdtemp(prefix="noise-")
    pov = os.path.join(d, "m.pov")
    out = os.path.join(d, "v.txt")
    with open(pov, "w") as f:
        f.write("#version 3.7;\nglobal_settings { assumed_gamma 1.0 %s }\n" % settings)
        f.write('#include "functions.inc"\n#declare F = %s\n' % fn)
        f.write('#fopen OUT "%s" write\n' % out)
        for (x, y, z) in points:
            if vector:
                f.write("#declare P = <%.17g,%.17g,%.17g>; #declare V = %s;\n" % (x, y, z, vector))
                f.write('#write(OUT, str(V.x,0,17), " ", str(V.y,0,17), " ", str(V.z,0,17), "\\n")\n')
            else:
                f.write('#write(OUT, str(F(%.17g,%.17g,%.17g),0,17), "\\n")\n' % (x, y, z))
        f.write("#fclose OUT\n")
    for _ in range(4):  # POV-Ray under load may time out starting its threads
        subprocess.run(["povray", "+I" + pov, "-D", "+W1", "+H1", "-F", "-GA"],
                       capture_output=True, cwd=d)
        try:
            with open(out) as f:
                vals = [tuple(map(float, line.split())) if vector else float(line) for line in f]
            if len(vals) == len(points):
                shutil.rmtree(d)
                return vals
        except FileNotFoundError:
            pass
    sys.exit("measure-noise: povray gave no values")


def coord(n):
    """A lattice coordinate whose hashed index is n."""
    return (n - OFFSET) % SIZE


def fail(msg):
    sys.stderr.write("measure-noise: " + msg + "\n")
    sys.exit(1)


def main():
    # 1. The label table along z: (0, 0, k) for every hashed Z.
    labels = {}
    zline = measure([(0, 0, coord(n)) for n in range(SIZE)])
    label = [labels.setdefault(v, len(labels)) for v in zline]
    if len(labels) != 256:
        fail("expected 256 distinct lattice values, got %d" % len(labels))

    # Rows along z are XOR shifts of the label line; a few samples name the
    # shift uniquely.
    samples = list(range(0, SIZE, 512))
    keys = {}
    for n in range(SIZE):
        keys.setdefault(tuple(label[n ^ z] for z in samples), []).append(n)
    if any(len(v) > 1 for v in keys.values()):
        fail("the sample columns do not name every shift")

    def shifts(rows):
        pts = [(i, j, coord(z)) for (i, j) in rows for z in samples]
        vals = measure(pts)
        out = []
        for r in range(len(rows)):
            key = tuple(labels.get(v, -1) for v in vals[r * len(samples):(r + 1) * len(samples)])
            if key not in keys:
                fail("row %s is not a shift of the label line" % (rows[r],))
            out.append(keys[key][0])
        return out

    # 2. The second table: the shift of the row (0, Y) for every Y.
    perm2 = shifts([(0, coord(n)) for n in range(SIZE)])
    if sorted(perm2) != list(range(SIZE)):
        fail("second table is not a permutation")
    inv2 = [0] * SIZE
    for n, v in enumerate(perm2):
        inv2[v] = n
    # 3. The first table: the row (X, Y0) names PERM1[X] ^ Y0.
    y0 = OFFSET % SIZE
    perm1 = [inv2[b] ^ y0 for b in shifts([(coord(n), 0) for n in range(SIZE)])]

    # 4. Each label's value and gradient, at a lattice point carrying it.
    where = {}
    for n in range(SIZE):
        where.setdefault(label[n], (0, 0, coord(n)))
    data = corner_data([where[lab] for lab in range(256)], None)
    for lab in range(256):
        if data[lab][0] != zline[(where[lab][2] + OFFSET) % SIZE]:
            fail("label value mismatch")
    # The vector noise of turbulence (vturbulence with one octave) has the
    # same structure and hash: 4 numbers per label for each component.
    vdata = corner_data([where[lab] for lab in range(256)], VTURB1)

    # 5. Check both models against POV-Ray at random points, also negative.
    rnd = random.Random(7)
    test = [(rnd.uniform(-60, 60), rnd.uniform(-60, 60), rnd.uniform(-60, 60)) for _ in range(3000)]
    hashes = (label, perm1, perm2)
    got = measure(test)
    worst = max(abs(model(p, hashes, data, 0) - g) for p, g in zip(test, got))
    vgot = measure(test, vector=VTURB1)
    vworst = max(abs(model(p, hashes, vdata, 4 * c) - g[c]) for p, g in zip(test, vgot) for c in range(3))
    sys.stderr.write("measure-noise: max |model - POV-Ray| over 3000 points: noise %.3g, "
                     "vector noise %.3g\n" % (worst, vworst))
    if worst > 1e-9 or vworst > 1e-9:
        fail("model does not reproduce POV-Ray")
    write_tables(hashes, data, vdata, worst, vworst)


VTURB1 = "vturbulence(2, 0.5, 1, P)"


def corner_data(where, vector):
    """Value and gradient of each component at the lattice points `where`:
    along axis a from P, f(P + t e_a) = (1-s)(V0 + G0 t) + s(V1 + G1 (t-1)),
    s = 3t^2 - 2t^3; t = 1/4 and 1/2 give two equations in G0 and G1 (V0
    and V1 are measured at t = 0 and 1).  Returns per point (V, Gx, Gy, Gz)
    for each component, concatenated."""
    pts = []
    for p in where:
        pts.append(p)
        for a in range(3):
            for t in (0.25, 0.5, 1.0):
                q = list(p)
                q[a] += t
                pts.append(tuple(q))
    vals = measure(pts, vector=vector)
    ncomp = 3 if vector else 1
    data = []
    for n in range(len(where)):
        b = vals[10 * n:10 * n + 10]
        row = []
        for c in range(ncomp):
            comp = [x[c] for x in b] if vector else b
            v0 = comp[0]
            row.append(v0)
            for a in range(3):
                f25, f5, v1 = comp[1 + 3 * a:4 + 3 * a]
                r1 = f5 - 0.5 * v0 - 0.5 * v1          # = .25 G0 - .25 G1
                r2 = f25 - 0.84375 * v0 - 0.15625 * v1  # = .2109375 G0 - .1171875 G1
                # G1 = G0 - 4 r1, so .09375 G0 = r2 - .46875 r1
                row.append((r2 - 0.46875 * r1) / 0.09375)
        data.append(tuple(row))
    return data


def model(p, hashes, data, first):
    """The measured model at p, from data[label][first:first + 4]."""
    label, perm1, perm2 = hashes
    cell = [math.floor(c) for c in p]
    total = 0.0
    for di in (0, 1):
        for dj in (0, 1):
            for dk in (0, 1):
                c = (cell[0] + di, cell[1] + dj, cell[2] + dk)
                X, Y, Z = ((c[0] + OFFSET) % SIZE, (c[1] + OFFSET) % SIZE, (c[2] + OFFSET) % SIZE)
                v, gx, gy, gz = data[label[perm2[perm1[X] ^ Y] ^ Z]][first:first + 4]
                w = 1.0
                for a in range(3):
                    t = abs(p[a] - c[a])
                    w *= 1.0 - t * t * (3.0 - 2.0 * t)
                d = [p[a] - c[a] for a in range(3)]
                total += w * (v + gx * d[0] + gy * d[1] + gz * d[2])
    return total


def write_tables(hashes, data, vdata, worst, vworst):
    label, perm1, perm2 = hashes
    o = sys.stdout
    o.write("/* noise_table.inc — data for noise.c, generated by scripts/measure-noise.py\n"
            " * from values printed by POV-Ray 3.7 (bozo and vturbulence at lattice and\n"
            " * edge points); the script's check over 3000 points: max |model - POV-Ray|\n"
            " * %.3g for the noise, %.3g for the vector noise.\n"
            " * Do not edit: rerun the script. */\n" % (worst, vworst))

    def table(name, ctype, vals, per):
        o.write("static const %s %s[%d] = {\n" % (ctype, name, len(vals)))
        for s in range(0, len(vals), per):
            o.write("    " + ", ".join(str(v) for v in vals[s:s + per]) + ",\n")
        o.write("};\n")

    table("noise_perm1", "uint16_t", perm1, 16)
    table("noise_perm2", "uint16_t", perm2, 16)
    table("noise_label", "uint8_t", label, 20)
    # Per label, four groups: the values, the gradients' x, y and z; in
    # each the vector noise's three components, then the noise (noise.c
    # works a corner's components side by side).
    o.write("static const double noise_data[256][16] = {\n")
    for d, vd in zip(data, vdata):
        row = [(vd[4 * k + j] if k < 3 else d[j]) for j in range(4) for k in range(4)]
        o.write("    {%s},\n" % ", ".join("%.17g" % x for x in row))
    o.write("};\n")


# The unit test's cases: name, kind, POV-Ray expression.  Kind "f" is a
# pattern function (F declared as the expression); kind "v" a vector
# expression of the point P.
SAMPLES = [
    ("bozo", "f", BOZO),
    ("granite", "f", "function { pattern { granite } }"),
    ("agate", "f", "function { pattern { agate } }"),
    ("agate_turb_03", "f", "function { pattern { agate agate_turb 0.3 } }"),
    ("gradient_turb", "f",
     "function { pattern { gradient x turbulence 0.1 octaves 3 omega 0.6 lambda 2.3 } }"),
    ("vturb_default", "v", "vturbulence(2, 0.5, 6, P)"),
    ("vturb_odd", "v", "vturbulence(2.1, 0.7, 4, P)"),
]


def samples():
    rnd = random.Random(1234)
    pts = [(rnd.uniform(-50, 50), rnd.uniform(-50, 50), rnd.uniform(-50, 50)) for _ in range(150)]
    pts += [(rnd.uniform(-2e4, 2e4), rnd.uniform(-2e4, 2e4), rnd.uniform(-2e4, 2e4)) for _ in range(50)]
    # The gradient case adds x to the turbulence: points at x = .5 keep
    # its value away from the wrap at 0 and 1.
    o = sys.stdout
    o.write("/* noise_povray.inc — POV-Ray 3.7's values at random points, written by\n"
            " * scripts/measure-noise.py --samples (povray evaluating each case's\n"
            " * function or vector expression); read by tests/unit/test_noise.c.\n"
            " * Do not edit: rerun the script. */\n")
    o.write("#define NOISE_SAMPLES %d\n" % len(pts))
    o.write("static const double noise_points[NOISE_SAMPLES][3] = {\n")
    for p in pts:
        o.write("    {%s},\n" % ", ".join("%.17g" % c for c in p))
    o.write("};\n")
    for name, kind, expr in SAMPLES:
        if name == "gradient_turb":
            vals = measure([(0.5, p[1], p[2]) for p in pts], fn=expr)
        elif kind == "f":
            vals = measure(pts, fn=expr)
        else:
            vals = measure(pts, vector=expr)
        if kind == "f":
            o.write("static const double pov_%s[NOISE_SAMPLES] = {\n" % name)
            for v in vals:
                o.write("    %.17g,\n" % v)
        else:
            o.write("static const double pov_%s[NOISE_SAMPLES][3] = {\n" % name)
            for v in vals:
                o.write("    {%s},\n" % ", ".join("%.17g" % c for c in v))
        o.write("};\n")


if __name__ == "__main__":
    if sys.argv[1:] == ["--samples"]:
        samples()
    else:
        main()
