#!/usr/bin/python3
"""Side-by-side dam break, isphbs against OpenFOAM interFoam (issue #5). Used by run.sh.

  side_by_side.py foam-case CASE.yaml DIR H END [--walls noSlip|slip] [--write-interval S]
                                                  write an interFoam case of the YAML's geometry
  side_by_side.py foam-front DIR OUT.csv          front x(t) from the written alpha.water fields
  side_by_side.py foam-column DIR OUT.csv         column height y(t) at the left wall, likewise
  side_by_side.py foam-reference DIR OUT.csv      both, as a reference csv (time, front_x,
                                                  column_height) with a header saying how
  side_by_side.py wall-profile PNG TIMES FOAM_DIR... [--isphbs RUN_DIR]
                                                  the water depth over the first cells from the
                                                  left wall at the given times (comma-separated),
                                                  interFoam runs and an isphbs run, plotted
  side_by_side.py report OUT_DIR CASE.yaml PNG [REFERENCE]
                                                  error against the case's front reference
                                                  (the first, or the one named), table, plot

The interFoam case is generated here from the isphbs case file: the water column is
fluid.blocks[0].box, the tank and the floor obstacle come from walls[0].polyline (a floor
with one rectangular step up and down), viscosity and gravity from fluid.*. The mesh is a
tensor product of blocks whose edges lie on the column's sides and the obstacle's faces, so
setFields fills the column exactly at every resolution (no staircase in the initial volume).
Water/air properties other than the water viscosity are those of the reference computation
(cases/dam_break/reference/openfoam_interfoam_dambreak_tutorial.csv: air rho 1, nu 1.48e-5,
surface tension 0.07); solver settings are interFoam's usual laminar ones (maxCo 1, PIMPLE
with 3 pressure correctors, MULES). The walls are no-slip, as in the tutorial, unless
`--walls slip`: the free-slip interFoam is the reference for the column height at the left
wall, where a no-slip wall holds back the receding contact line (docs/validation.md, "The
column at the left wall: a no-slip contact line").
"""
import csv
import glob
import json
import math
import os
import sys

import numpy as np
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "docs", "plots"))
import read_particles as rp  # noqa: E402  (the project's reader of isphbs runs)

HEADER = """FoamFile
{{
    version 2.0;
    format ascii;
    class {cls};
    location "{loc}";
    object {obj};
}}
"""


def foam_file(path, cls, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    loc = os.path.basename(os.path.dirname(path))
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, loc=loc, obj=obj) + body)


def geometry(case_path):
    """Column, tank and obstacle of the isphbs dam-break case."""
    with open(case_path) as f:
        c = yaml.safe_load(f)
    box = c["fluid"]["blocks"][0]["box"]
    poly = c["walls"][0]["polyline"]
    xs = [p[0] for p in poly]
    ys = [p[1] for p in poly]
    x0, x1, floor, top = min(xs), max(xs), min(ys), max(ys)
    bump = [p for p in poly if p[1] > floor and x0 < p[0] < x1]
    if len(bump) != 2 or bump[0][1] != bump[1][1]:
        sys.exit("side_by_side: walls[0].polyline is not a tank floor with one rectangular obstacle")
    g = c["fluid"].get("gravity", [0.0, -9.81])
    return {
        "x0": x0, "x1": x1, "y0": floor, "y1": top,
        "col_x": box["max"][0], "col_y": box["max"][1],
        "obs_x0": min(p[0] for p in bump), "obs_x1": max(p[0] for p in bump), "obs_h": bump[0][1],
        "nu": c["fluid"].get("viscosity", 1.0e-6), "g": g,
    }


def block_mesh(geo, h):
    """blockMeshDict body: 4 x 3 blocks minus the obstacle, about h per cell."""
    xs = sorted({geo["x0"], geo["col_x"], geo["obs_x0"], geo["obs_x1"], geo["x1"]})
    ys = sorted({geo["y0"], geo["obs_h"], geo["col_y"], geo["y1"]})
    nx = [max(1, round((b - a) / h)) for a, b in zip(xs, xs[1:])]
    ny = [max(1, round((b - a) / h)) for a, b in zip(ys, ys[1:])]
    dz = h
    npl = len(xs) * len(ys)

    def v(i, j, k):
        return k * npl + j * len(xs) + i

    def solid(i, j):  # block (i, j) is the obstacle
        return not (0 <= i < len(nx) and 0 <= j < len(ny)) or (
            xs[i] >= geo["obs_x0"] and xs[i + 1] <= geo["obs_x1"] and ys[j + 1] <= geo["obs_h"])

    verts = [(x, y, z) for z in (0.0, dz) for y in ys for x in xs]
    blocks, patches = [], {"leftWall": [], "rightWall": [], "lowerWall": [], "atmosphere": [], "frontAndBack": []}
    cells = 0
    for j in range(len(ny)):
        for i in range(len(nx)):
            if solid(i, j):
                continue
            c = [v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i, j + 1, 0),
                 v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1)]
            blocks.append("    hex ({}) ({} {} 1) simpleGrading (1 1 1)".format(" ".join(map(str, c)), nx[i], ny[j]))
            cells += nx[i] * ny[j]
            sides = {"left": ((i - 1, j), (c[0], c[4], c[7], c[3])), "right": ((i + 1, j), (c[1], c[2], c[6], c[5])),
                     "bottom": ((i, j - 1), (c[0], c[1], c[5], c[4])), "top": ((i, j + 1), (c[3], c[7], c[6], c[2]))}
            for side, (nb, face) in sides.items():
                if not solid(*nb):
                    continue
                if side == "left" and i == 0:
                    name = "leftWall"
                elif side == "right" and i == len(nx) - 1:
                    name = "rightWall"
                elif side == "top" and j == len(ny) - 1:
                    name = "atmosphere"
                else:
                    name = "lowerWall"  # the floor and the obstacle's faces
                patches[name].append(face)
            patches["frontAndBack"] += [(c[0], c[3], c[2], c[1]), (c[4], c[5], c[6], c[7])]
    types = {"leftWall": "wall", "rightWall": "wall", "lowerWall": "wall", "atmosphere": "patch", "frontAndBack": "empty"}
    body = "scale 1;\n\nvertices\n(\n" + "".join("    ({:.9g} {:.9g} {:.9g})\n".format(*p) for p in verts) + ");\n\n"
    body += "blocks\n(\n" + "\n".join(blocks) + "\n);\n\nedges ();\n\nboundary\n(\n"
    for name, faces in patches.items():
        body += "    {}\n    {{\n        type {};\n        faces\n        (\n".format(name, types[name])
        body += "".join("            ({})\n".format(" ".join(map(str, f))) for f in faces)
        body += "        );\n    }\n"
    body += ");\n\nmergePatchPairs ();\n"
    return body, cells


def foam_case(case_path, out, h, end, walls_bc="noSlip", write_interval=0.005):
    geo = geometry(case_path)
    mesh, cells = block_mesh(geo, h)
    foam_file(f"{out}/system/blockMeshDict", "dictionary", "blockMeshDict", mesh)
    foam_file(f"{out}/system/controlDict", "dictionary", "controlDict", f"""
application interFoam;
startFrom startTime;
startTime 0;
stopAt endTime;
endTime {end};
deltaT 1e-4;
writeControl adjustableRunTime;
writeInterval {write_interval};
purgeWrite 0;
writeFormat ascii;
writePrecision 8;
writeCompression off;
timeFormat general;
timePrecision 6;
runTimeModifiable no;
adjustTimeStep yes;
maxCo 1;
maxAlphaCo 1;
maxDeltaT 1;
""")
    foam_file(f"{out}/system/fvSchemes", "dictionary", "fvSchemes", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U) Gauss linearUpwind grad(U);
    div(phi,alpha) Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    foam_file(f"{out}/system/fvSolution", "dictionary", "fvSolution", """
solvers
{
    "alpha.water.*"
    {
        nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1; MULESCorr yes; nLimiterIter 5;
        solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0;
    }
    "pcorr.*" { solver PCG; preconditioner DIC; tolerance 1e-5; relTol 0; }
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-7; relTol 0.05; }
    p_rghFinal { $p_rgh; relTol 0; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-6; relTol 0; }
}
PIMPLE { momentumPredictor no; nOuterCorrectors 1; nCorrectors 3; nNonOrthogonalCorrectors 0; }
relaxationFactors { equations { ".*" 1; } }
""")
    foam_file(f"{out}/system/setFieldsDict", "dictionary", "setFieldsDict", f"""
defaultFieldValues ( volScalarFieldValue alpha.water 0 );
regions
(
    boxToCell
    {{
        box ({geo['x0'] - 1} {geo['y0'] - 1} -1) ({geo['col_x']} {geo['col_y']} 1);
        fieldValues ( volScalarFieldValue alpha.water 1 );
    }}
);
""")
    foam_file(f"{out}/constant/transportProperties", "dictionary", "transportProperties", f"""
phases (water air);
water {{ transportModel Newtonian; nu {geo['nu']}; rho 1000; }}
air {{ transportModel Newtonian; nu 1.48e-05; rho 1; }}
sigma 0.07;
""")
    foam_file(f"{out}/constant/turbulenceProperties", "dictionary", "turbulenceProperties", "simulationType laminar;\n")
    foam_file(f"{out}/constant/g", "uniformDimensionedVectorField", "g",
              "dimensions [0 1 -2 0 0 0 0];\nvalue ({} {} 0);\n".format(*geo["g"]))
    walls = ("leftWall", "rightWall", "lowerWall")

    def field(name, cls, dims, internal, wall_bc, atmosphere_bc):
        b = f"dimensions {dims};\ninternalField uniform {internal};\nboundaryField\n{{\n"
        b += "".join(f"    {w} {{ {wall_bc} }}\n" for w in walls)
        b += f"    atmosphere {{ {atmosphere_bc} }}\n    frontAndBack {{ type empty; }}\n}}\n"
        foam_file(f"{out}/0/{name}", cls, name, b)

    field("alpha.water", "volScalarField", "[0 0 0 0 0 0 0]", "0", "type zeroGradient;",
          "type inletOutlet; inletValue uniform 0; value uniform 0;")
    field("U", "volVectorField", "[0 1 -1 0 0 0 0]", "(0 0 0)", f"type {walls_bc};",
          "type pressureInletOutletVelocity; value uniform (0 0 0);")
    field("p_rgh", "volScalarField", "[1 -1 -2 0 0 0 0]", "0", "type fixedFluxPressure; value uniform 0;",
          "type totalPressure; p0 uniform 0; value uniform 0;")
    with open(f"{out}/case.json", "w") as f:
        json.dump({"h": h, "cells": cells, "end": end, "walls": walls_bc, "geometry": geo}, f, indent=1)
    print(cells)


def read_internal(path):
    """internalField of an ascii OpenFOAM field file, as a list of floats or tuples."""
    with open(path) as f:
        text = f.read()
    head = text.index("internalField")
    rest = text[head + len("internalField"):].lstrip()
    if rest.startswith("uniform"):
        return None, rest.split(";")[0].split(None, 1)[1]
    open_ = rest.index("(")
    n = int(rest[:open_].split()[-1])
    close = rest.index("\n)", open_)
    items = rest[open_ + 1:close].split("\n")
    items = [s for s in (s.strip() for s in items) if s]
    if items[0].startswith("("):
        vals = [tuple(float(x) for x in s.strip("()").split()) for s in items]
    else:
        vals = [float(s) for s in items]
    assert len(vals) == n, path
    return vals, None


def read_alpha(out, time_dir, cells):
    """alpha.water of one written time, a value per cell (a uniform field expanded)."""
    alpha, uniform = read_internal(f"{out}/{time_dir}/alpha.water")
    return alpha if alpha is not None else [float(uniform)] * cells


def foam_crossings(out, alongs):
    """alpha.water = 0.5 crossing(t) along the first line of cell centres next to a wall,
    walking from that wall over the contiguous water (linear between centres): along = 0,
    the bottom row (the front x); along = 1, the column of cells at the left wall (the
    column height y). One list of (t, crossing) per entry of `alongs`; each written field
    is read once for all of them."""
    centres, _ = read_internal(f"{out}/0/C")
    lines = []
    for along in alongs:
        low = min(c[1 - along] for c in centres)
        lines.append(sorted((c[along], k) for k, c in enumerate(centres) if c[1 - along] < low + 1e-9))
    times = sorted((float(d), d) for d in os.listdir(out)
                   if os.path.isfile(f"{out}/{d}/alpha.water") and d.replace(".", "").replace("e-", "").isdigit())
    rows = [[] for _ in alongs]
    for t, d in times:
        alpha = read_alpha(out, d, len(centres))
        for line, out_rows in zip(lines, rows):
            x = float("nan")
            prev = None
            for xc, k in line:
                a = alpha[k]
                if a < 0.5:
                    x = xc if prev is None else prev[0] + (prev[1] - 0.5) / (prev[1] - a) * (xc - prev[0])
                    break
                prev = (xc, a)
            out_rows.append((t, x))
    return rows


def write_crossing(out, csv_path, along, name):
    with open(csv_path, "w") as f:
        f.write(f"time,{name}\n" + "".join(f"{t:.6g},{x:.6g}\n" for t, x in foam_crossings(out, (along,))[0]))


def foam_reference(out, csv_path):
    """The front and the column of an interFoam run as a reference csv in the layout of
    cases/dam_break/reference/openfoam_interfoam_dambreak_tutorial.csv; the front is left
    empty once it has reached the obstacle, where it is no longer the front along the floor."""
    with open(f"{out}/case.json") as f:
        meta = json.load(f)
    geo = meta["geometry"]
    front, column = foam_crossings(out, (0, 1))
    front = dict(front)
    a = geo["col_x"] - geo["x0"]
    with open(csv_path, "w") as f:
        f.write(f"# 2D dam break computed with OpenFOAM v1912 interFoam (Debian package) by side_by_side.py foam-case:\n"
                f"# {meta['cells']} cells, h = {meta['h']:g} m (a/h = {a / meta['h']:.0f}), walls {meta['walls']} for U, "
                f"laminar, nu_water {geo['nu']:g}, air rho 1 nu 1.48e-5, surface tension 0.07.\n"
                f"# Geometry (m): tank {geo['x1'] - geo['x0']:g} x {geo['y1'] - geo['y0']:g}, column {a:g} x "
                f"{geo['col_y'] - geo['y0']:g}, obstacle {geo['obs_x0']:g}..{geo['obs_x1']:g} x {geo['obs_h']:g}.\n"
                "# front_x: alpha.water = 0.5 crossing along the first row of cell centres above the floor, empty once it\n"
                "# has reached the obstacle; column_height: the same crossing up the first column of cell centres at the\n"
                "# left wall (h/2 from it).\n")
        f.write("time,front_x,column_height\n")
        for t, y in column:
            x = front.get(t, float("nan"))
            xs = f"{x:.6g}" if math.isfinite(x) and x < geo["obs_x0"] else ""
            f.write(f"{t:.6g},{xs},{y:.6g}\n")


def foam_depth_near_wall(out, t, width):
    """Water depth sum(alpha dy) of each column of cells whose centre is within `width` of
    the left wall at time t: (x of the column centres, depths)."""
    centres, _ = read_internal(f"{out}/0/C")
    volumes, _ = read_internal(f"{out}/0/V")
    alpha = read_alpha(out, f"{t:g}", len(centres))
    with open(f"{out}/case.json") as f:
        geo = json.load(f)["geometry"]
    columns = {}
    for (x, _, _), v, a in zip(centres, volumes, alpha):
        if x - geo["x0"] < width:
            s = columns.setdefault(round(x, 9), [0.0, 0.0])
            s[0] += v
            s[1] += v * a
    xs = sorted(columns)
    # every column spans the tank's height there (no obstacle near the left wall): its cells'
    # volume over that height is its width x thickness, and the water's share of it the depth.
    return xs, [columns[x][1] / columns[x][0] * (geo["y1"] - geo["y0"]) for x in xs]


def sph_depth_near_wall(run, t, width):
    """Top fluid particle + dx/2 of the contiguous water in a 2 dx wide strip centred every dx
    from the left wall, at the snapshot nearest t (the column measure of
    coupling/run_measures.h, strip by strip; a strip as narrow as dx can miss a particle
    column and read a gap)."""
    with open(f"{run}/case.yaml") as f:
        c = yaml.safe_load(f)
    dx = float(c["fluid"]["dx"])
    x0 = min(p[0] for p in c["walls"][0]["polyline"])
    snap = rp.snapshot(run, rp.nearest_snapshot(run, t))
    pos = snap["position"][snap["kind"] == rp.FLUID]
    xs, ys = [], []
    for k in range(int(width / dx)):
        mid = x0 + (k + 0.5) * dx
        strip = pos[np.abs(pos[:, 0] - mid) < dx]
        if len(strip):
            xs.append(mid)
            ys.append(rp.contiguous_reach(strip[:, 1], dx) + 0.5 * dx)
    return xs, ys


def wall_profile(png, times, foam_dirs, sph_run, width=0.06):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(times), figsize=(4.2 * len(times), 4), constrained_layout=True, squeeze=False)
    for ax, t in zip(axes[0], times):
        for k, d in enumerate(foam_dirs):
            with open(f"{d}/case.json") as f:
                meta = json.load(f)
            xs, ys = foam_depth_near_wall(d, t, width)
            ax.plot(1000 * np.asarray(xs), ys, "o-" if meta["walls"] == "noSlip" else "s--", ms=3, color=f"C{k}",
                    label=f"interFoam, {meta['walls']} walls, h = {1000 * meta['h']:.2f} mm")
        if sph_run:
            xs, ys = sph_depth_near_wall(sph_run, t, width)
            ax.plot(1000 * np.asarray(xs), ys, "^:", ms=3, color="C3", label="isphbs (top particle + dx/2, 2 dx strips every dx)")
        ax.set_title(f"t = {t:g} s", fontsize=9)
        ax.set_xlabel("distance from the left wall (mm)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("water depth (m)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Dam break: the water next to the left wall (interFoam: sum of alpha dy per column of cells)", fontsize=10)
    fig.savefig(png, dpi=110)
    print(png)


def interpolate(series, t):
    """Linear in t, clamped at the ends: coupling/reference_error.cpp's interpolate."""
    for (t0, v0), (t1, v1) in zip(series, series[1:]):
        if t0 <= t <= t1:
            return v0 + (v1 - v0) * (t - t0) / (t1 - t0) if t1 > t0 else v1
    return series[0][1] if t < series[0][0] else series[-1][1]


def front_error(series, ref_csv, t_min, t_max):
    """rms of (x - x_ref)/x_ref over the reference samples in [t_min, t_max] and the simulated
    time: the definition of coupling/reference_error.cpp (quantity 'front')."""
    t_end = series[-1][0]
    s, n = 0.0, 0
    with open(ref_csv) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            try:
                tk, vk = float(r["time"]), float(r["front_x"])
            except (TypeError, ValueError):
                continue
            if not (math.isfinite(tk) and math.isfinite(vk)) or tk < t_min or tk > t_max or tk > t_end or vk == 0:
                continue
            e = (interpolate(series, tk) - vk) / vk
            s += e * e
            n += 1
    return math.sqrt(s / n) if n else float("nan"), n


def wall_at_error(e, runs, key):
    """Least OpenFOAM time (runs' `key`) reaching a front error <= e, on the curve through the
    runs in order of cost, log-log linear between neighbours. Returns (time, how): how is
    'interpolated', 'run' (a run itself is the cheapest), 'upper' (OpenFOAM's cheapest run is
    already better than e: its time bounds the need from above) or 'lower' (no run reaches e:
    the dearest run's time bounds it from below)."""
    rs = sorted(runs, key=lambda r: r[key])
    if rs[0]["error"] <= e:
        return rs[0][key], "upper"
    best = None
    for r0, r1 in zip(rs, rs[1:]):
        if r1["error"] <= e < r0["error"]:
            w = (math.log(r0["error"]) - math.log(e)) / (math.log(r0["error"]) - math.log(r1["error"]))
            t = math.exp(math.log(r0[key]) + w * (math.log(r1[key]) - math.log(r0[key])))
            best = t if best is None else min(best, t)
    if best is not None:
        return best, "interpolated"
    return rs[-1][key], "lower"


def read_times(d):
    out = {}
    with open(f"{d}/times.txt") as f:
        for line in f:
            name, wall, cpu, rc = line.split()
            out[name] = (float(wall), float(cpu), int(rc))
    return out


def load_stats(out):
    rows = []
    with open(f"{out}/load.csv") as f:
        for line in f:
            p = line.strip().split(",")
            if len(p) == 4:
                rows.append((int(p[0]), float(p[1])))
    def phase(t0, t1):
        v = [l for t, l in rows if t0 <= t <= t1]
        return (min(v), sum(v) / len(v), max(v)) if v else (float("nan"),) * 3
    marks = {}
    for m in ("phase_start", "phase_two", "phase_end"):
        with open(f"{out}/{m}") as f:
            marks[m] = int(f.read())
    return {"side_by_side": phase(marks["phase_start"], marks["phase_two"]),
            "isphbs_2_threads": phase(marks["phase_two"], marks["phase_end"]),
            "seconds": (marks["phase_two"] - marks["phase_start"], marks["phase_end"] - marks["phase_two"])}


def sph_front_snapshots(d, dx):
    """isphbs front at its snapshots, as coupling/run_measures.cpp: the contiguous reach of the
    fluid particles within 1.5 dx of the lowest one, plus dx/2."""
    import h5py
    ts, xs = [], []
    try:
        f = h5py.File(f"{d}/particles.h5", "r")
    except OSError:
        return ts, xs
    with f:
        for k in sorted(f["snapshots"]):
            g = f["snapshots"][k]
            p = g["position"][:][g["kind"][:] == 0]
            if not len(p):
                continue
            ts.append(float(g.attrs["time"]))
            xs.append(rp.contiguous_reach(p[p[:, 1] < p[:, 1].min() + 1.5 * dx, 0], dx) + 0.5 * dx)
    return ts, xs


def report(out, case, png, ref_name=None):
    with open(case) as f:
        c = yaml.safe_load(f)
    refs = [r for r in c["reference"] if r["quantity"] == "front" and ref_name in (None, r["name"])]
    if not refs:
        sys.exit(f"side_by_side: {case} has no front reference{' named ' + ref_name if ref_name else ''}")
    ref = refs[0]
    ref_csv = os.path.join(os.path.dirname(case), ref["file"])
    t_min, t_max = ref.get("t_min", 0.0), ref["t_max"]
    box = c["fluid"]["blocks"][0]["box"]
    a = box["max"][0] - box["min"][0]

    foam = []
    for d in sorted(glob.glob(f"{out}/openfoam/a_*"), key=lambda p: int(p.rsplit("_", 1)[1])):
        with open(f"{d}/case.json") as f:
            meta = json.load(f)
        t = read_times(d)
        if "interFoam" not in t or t["interFoam"][2] != 0 or not os.path.exists(f"{d}/front.csv"):
            print(f"report: {d} did not finish; left out")
            continue
        with open(f"{d}/front.csv") as f:
            series = [(float(x), float(y)) for x, y in (line.strip().split(",") for line in f.readlines()[1:])]
        series = [(x, y) for x, y in series if math.isfinite(y)]
        err, n = front_error(series, ref_csv, t_min, t_max)
        with open(f"{d}/log.interFoam") as f:
            steps = sum(1 for line in f if line.startswith("Time = "))
        foam.append({"steps": steps, "dir": d, "a_over_h": a / meta["h"], "h": meta["h"], "cells": meta["cells"], "error": err, "samples": n,
                     "wall": t["interFoam"][0], "cpu": t["interFoam"][1],
                     "wall_all": sum(t[k][0] for k in ("blockMesh", "setFields", "interFoam")),
                     "cpu_all": sum(t[k][1] for k in ("blockMesh", "setFields", "interFoam")), "front": series})
    sph = []
    for d in glob.glob(f"{out}/isphbs/a_*_t*"):
        t = read_times(d)
        with open(f"{d}/run.json") as f:
            run = json.load(f)
        if not os.path.exists(f"{d}/summary.json"):
            print(f"report: {d} has no summary.json; left out")
            continue
        with open(f"{d}/summary.json") as f:
            s = json.load(f)
        fr = next(x for x in s["references"] if x["name"] == ref["name"])
        n_over = run["a_over_dx"]
        sph.append({"dir": d, "a_over_dx": n_over, "dx": a / n_over, "threads": run["threads"],
                    "omp": run.get("omp_wait_policy", "default"),
                    "dt_max": c["time"]["dt_max"] if run["dt_max"] == "case" else float(run["dt_max"]),
                    "variant": ("case file" if run["dt_max"] == "case" else f"dt_max {run['dt_max']}")
                    + ("" if run.get("omp_wait_policy", "default") == "default" else f", OMP {run['omp_wait_policy']}")
                    + (f", {run['set']}" if run.get("set") else ""),
                    "error": fr["error"], "samples": fr.get("samples"), "wall": s["wall_time_s"],
                    "wall_process": t["isphbs"][0], "cpu": t["isphbs"][1], "status": s.get("status"),
                    "particles": s.get("particles", {}).get("fluid"), "steps": s.get("steps"),
                    "ppe": s.get("ppe_iterations_mean"),
                    "ppe_share": s.get("ppe_share"), "dt_mean": s.get("dt_mean")})
    sph.sort(key=lambda r: (r["threads"], not r["variant"].startswith("case file"), r["variant"], r["a_over_dx"]))

    L = ["### OpenFOAM v1912 interFoam, 1 core", "",
         "| a/h | cells | steps | interFoam wall (s) | interFoam CPU (s) | core share | with blockMesh + setFields, wall (s) | front error |",
         "|---|---|---|---|---|---|---|---|"]
    for r in foam:
        L.append(f"| {r['a_over_h']:.0f} | {r['cells']} | {r['steps']} | {r['wall']:.2f} | {r['cpu']:.2f} | {r['cpu'] / r['wall']:.2f} | {r['wall_all']:.2f} | "
                 f"{100 * r['error']:.2f} % |")
    L += ["", "core share: CPU / wall time, the part of a core the process got (1 thread: at most 1).",
          "", "### isphbs", "",
          "| a/dx | threads | dt_max (s) | fluid particles | steps | PPE it./step (PPE share of wall) | wall_time_s (s) | process wall (s) | process CPU (s) | core share | front error | status |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in sph:
        ppe = f"{r['ppe']:.0f} ({100 * r['ppe_share']:.0f} %)" if isinstance(r["ppe"], (int, float)) else "–"
        L.append(f"| {r['a_over_dx']} | {r['threads']}{'' if r['omp'] == 'default' else ', OMP ' + r['omp']} | {r['dt_max']:g} | {r['particles']} | {r['steps']} | {ppe} | {r['wall']:.2f} | "
                 f"{r['wall_process']:.2f} | {r['cpu']:.2f} | {r['cpu'] / r['wall_process']:.2f} | {100 * r['error']:.2f} % | {r['status']} |")

    L += ["", "### Ratio OpenFOAM time / isphbs time at equal or better front error", "",
          "Wall and CPU time of each process (isphbs: the whole `isphbs run`, scene build included; "
          "wall_time_s above is its time loop). OpenFOAM's time for the isphbs run's error: log-log "
          "between its runs in order of cost; ≤ / ≥: outside OpenFOAM's range, a bound.", "",
          "| isphbs run | front error | isphbs wall (s) | interFoam wall (s) | ratio | blockMesh + setFields + interFoam wall (s) | ratio | isphbs CPU (s) | interFoam CPU (s) | CPU ratio |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    ratios = []
    sign = {"upper": "≤ ", "lower": "≥ ", "interpolated": "", "run": ""}
    for r in sph:
        fw, hw = wall_at_error(r["error"], foam, "wall")
        fa, ha = wall_at_error(r["error"], foam, "wall_all")
        fc, hc = wall_at_error(r["error"], foam, "cpu")
        rw, ra, rc = fw / r["wall_process"], fa / r["wall_process"], fc / r["cpu"]
        label = f"a/dx = {r['a_over_dx']}, {r['threads']} thread{'s' if r['threads'] > 1 else ''}, {r['variant']}"
        ratios.append({"run": label, "error": r["error"], "wall_ratio": rw, "wall_bound": hw, "pipeline_ratio": ra,
                       "cpu_ratio": rc, "cpu_bound": hc})
        L.append(f"| {label} | {100 * r['error']:.2f} % | {r['wall_process']:.2f} | {sign[hw]}{fw:.2f} | {sign[hw]}{rw:.3g} | "
                 f"{sign[ha]}{fa:.2f} | {sign[ha]}{ra:.3g} | {r['cpu']:.2f} | {sign[hc]}{fc:.2f} | {sign[hc]}{rc:.3g} |")
    best = max(ratios, key=lambda q: q["wall_ratio"])
    best_cpu = max(ratios, key=lambda q: q["cpu_ratio"])
    L += ["", f"Best wall-time ratio: {best['wall_ratio']:.3g} ({best['run']}; target >= 10). "
          f"Best CPU-time ratio: {best_cpu['cpu_ratio']:.3g} ({best_cpu['run']})."]
    try:
        ld = load_stats(out)
        L += ["", f"Load average (1 min; 2 cores): {ld['side_by_side'][0]:.1f}–{ld['side_by_side'][2]:.1f} "
              f"(mean {ld['side_by_side'][1]:.1f}) during the side-by-side phase ({ld['seconds'][0]} s), "
              f"{ld['isphbs_2_threads'][0]:.1f}–{ld['isphbs_2_threads'][2]:.1f} (mean {ld['isphbs_2_threads'][1]:.1f}) "
              f"during the isphbs 2-thread runs ({ld['seconds'][1]} s)."]
    except (OSError, ValueError):
        ld = None
    text = "\n".join(L) + "\n"
    print(text)
    with open(f"{out}/table.md", "w") as f:
        f.write(text)
    with open(f"{out}/results.json", "w") as f:
        json.dump({"openfoam": [{k: v for k, v in r.items() if k != "front"} for r in foam], "isphbs": sph,
                   "ratios": ratios, "load": ld}, f, indent=1)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5.2), gridspec_kw={"width_ratios": [1.3, 1]})
    ax.loglog([r["wall"] for r in foam], [100 * r["error"] for r in foam], "o-", color="C0", label="interFoam, 1 core, wall")
    ax.loglog([r["wall_all"] for r in foam], [100 * r["error"] for r in foam], "o--", color="C9", ms=3,
              label="blockMesh + setFields + interFoam, wall")
    ax.loglog([r["cpu"] for r in foam], [100 * r["error"] for r in foam], "o:", color="C0", mfc="none", label="interFoam, CPU time")
    for r in foam:
        ax.annotate(f"a/h={r['a_over_h']:.0f}", (r["wall"], 100 * r["error"]), textcoords="offset points", xytext=(4, 4), fontsize=7)
    series = {}
    for r in sph:
        series.setdefault((r["threads"], r["variant"]), []).append(r)
    styles = {(1, "case file"): "C3", (2, "case file, OMP passive"): "C1", (1, "dt_max 0.002"): "C2", (2, "case file"): "C5"}
    for k, ((thr, var), rs) in enumerate(sorted(series.items(), key=lambda kv: (kv[0][0], kv[0][1]))):
        col = styles.get((thr, var), f"C{4 + k}")
        rs = sorted(rs, key=lambda r: r["a_over_dx"])
        ax.loglog([r["wall_process"] for r in rs], [100 * r["error"] for r in rs], "s-", color=col,
                  label=f"isphbs, {thr} thread{'s' if thr > 1 else ''}, {var}, wall")
        if thr == 1:
            ax.loglog([r["cpu"] for r in rs], [100 * r["error"] for r in rs], "s:", color=col, mfc="none",
                      label=f"isphbs, 1 thread, {var}, CPU time")
            for r in rs:
                ax.annotate(f"a/dx={r['a_over_dx']}", (r["wall_process"], 100 * r["error"]), textcoords="offset points",
                            xytext=(4, -10), fontsize=7)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"front error, rms relative, t ≤ {t_max:g} s (%)")
    ax.set_title(f"Dam break: front error against the reference {ref['name']}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    from matplotlib.ticker import FuncFormatter
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:g}" if f"{v:g}".lstrip("0.")[:1] in ("2", "3", "5") else ""))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.legend(fontsize=6.5, loc="lower left")
    with open(ref_csv) as f:
        rr = [(float(r["time"]), float(r["front_x"])) for r in csv.DictReader(l for l in f if not l.startswith("#"))
              if r["front_x"] not in ("", None) and float(r["time"]) <= t_max + 0.01]
    bx.plot([p[0] for p in rr], [p[1] for p in rr], "k*", ms=8, label=f"reference ({ref['name']})")
    for k, r in enumerate(foam):
        bx.plot([p[0] for p in r["front"]], [p[1] for p in r["front"]], "-", color=plt.cm.Blues(0.35 + 0.65 * k / max(1, len(foam) - 1)),
                lw=1, label=f"interFoam a/h={r['a_over_h']:.0f}")
    for k, r in enumerate(r for r in sph if r["threads"] == 1 and r["variant"] == "case file"):
        t, x = sph_front_snapshots(r["dir"], r["dx"])
        if t:
            bx.plot(t, x, "s--", color=plt.cm.Reds(0.45 + 0.25 * k), ms=4, lw=0.8, label=f"isphbs a/dx={r['a_over_dx']} (snapshots)")
    bx.set_xlabel("t (s)")
    bx.set_ylabel("front x (m)")
    bx.set_xlim(0, t_max + 0.005)
    bx.set_title("Front x(t); isphbs error uses its per-step front (summary.json)", fontsize=9)
    bx.grid(True, alpha=0.3)
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print("plot:", png)


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "foam-case" and len(sys.argv) in (6, 8, 10):
        opts = dict(zip(sys.argv[6::2], sys.argv[7::2]))
        if set(opts) - {"--walls", "--write-interval"} or opts.get("--walls", "noSlip") not in ("noSlip", "slip"):
            sys.exit(__doc__)
        foam_case(sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5]),
                  opts.get("--walls", "noSlip"), float(opts.get("--write-interval", 0.005)))
    elif cmd == "foam-front" and len(sys.argv) == 4:
        write_crossing(sys.argv[2], sys.argv[3], 0, "front_x")
    elif cmd == "foam-column" and len(sys.argv) == 4:
        write_crossing(sys.argv[2], sys.argv[3], 1, "column_height")
    elif cmd == "foam-reference" and len(sys.argv) == 4:
        foam_reference(sys.argv[2], sys.argv[3])
    elif cmd == "wall-profile" and len(sys.argv) >= 5:
        args = sys.argv[4:]
        sph_run = None
        if "--isphbs" in args:
            k = args.index("--isphbs")
            sph_run = args[k + 1] if k + 1 < len(args) else sys.exit(__doc__)
            args = args[:k] + args[k + 2:]
        wall_profile(sys.argv[2], [float(t) for t in sys.argv[3].split(",")], args, sph_run)
    elif cmd == "report" and len(sys.argv) in (5, 6):
        report(sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5] if len(sys.argv) == 6 else None)
    else:
        sys.exit(__doc__)
