#!/usr/bin/env python3
"""The scatter of insertion orbits of an `arcc sweep` summary (reported
`vehicle_dynamics.periapsis_altitude_m` and `vehicle_dynamics.apoapsis_altitude_m`), as SVG,
with the acceptance box of the Monte Carlo requirement (100 +- 5 km x 400 +- 15 km).
Prints the runs outside the box or not ended on mission_complete, with why.

    python3 scripts/orbit_scatter.py SUMMARY.csv OUT.svg

Standard library only.
"""

import csv
import sys

from ascent_summary import nice_range, panel  # the scripts' one SVG panel (this file's directory is on sys.path)

# The lowest altitude under J2 is the periapsis the guidance targets (issue 11); the
# osculating one is the fallback for summaries that lack it.
PE_J2, PE, AP = ("vehicle_dynamics.j2_periapsis_altitude_m", "vehicle_dynamics.periapsis_altitude_m",
                 "vehicle_dynamics.apoapsis_altitude_m")


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: orbit_scatter.py SUMMARY.csv OUT.svg")
    rows = list(csv.DictReader(open(sys.argv[1], newline="")))
    if not rows or PE not in rows[0]:
        sys.exit(f"{sys.argv[1]}: no {PE} column (report it in the sweep)")
    pe_col = PE_J2 if PE_J2 in rows[0] else PE
    pts, bad = [], []
    for r in rows:
        pe, ap = float(r[pe_col]) / 1e3, float(r[AP]) / 1e3
        reason = r.get("stop_reason", "")
        inside = abs(pe - 100) <= 5 and abs(ap - 400) <= 15 and "mission_complete" in reason
        pts.append((pe, ap, inside))
        if not inside:
            bad.append((r.get("run", "?"), pe, ap, reason))
    w, h, m = 420, 360, 80
    width = 2 * (w + 2 * m)
    s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{h + 2 * m}" font-family="sans-serif">',
         f'<rect width="{width}" height="{h + 2 * m}" fill="white"/>',
         f'<text x="{width / 2}" y="24" text-anchor="middle" font-size="14">Insertion orbits of {len(rows)} runs '
         f'({len(rows) - len(bad)} within 100 +- 5 x 400 +- 15 km, the green box)</text>']
    pes = [p[0] for p in pts]
    aps = [p[1] for p in pts]
    pad_x = max(0.1, 0.15 * (max(pes) - min(pes)))
    pad_y = max(0.01, 0.15 * (max(aps) - min(aps)))
    views = [((90.0, 110.0, 370.0, 430.0), "the requirement"),
             ((min(pes) - pad_x, max(pes) + pad_x, min(aps) - pad_y, max(aps) + pad_y), "zoomed to the runs")]
    xlabel = f'{"lowest altitude under J2" if pe_col == PE_J2 else "periapsis altitude"} (km)'
    for v, ((x0, x1, y0, y1), label) in enumerate(views):
        out, fx, fy = panel(v * (w + 2 * m) + m, m, w, h, (x0, x1), (y0, y1), xlabel,
                            "apoapsis altitude (km)", label)
        # Points and the box beyond a view's axes (its ranges widened to whole ticks, as the
        # panel draws them) sit on its edge.
        (x0, x1), _ = nice_range(x0, x1)
        (y0, y1), _ = nice_range(y0, y1)
        sx = lambda x, x0=x0, x1=x1, fx=fx: fx(min(max(x, x0), x1))
        sy = lambda y, y0=y0, y1=y1, fy=fy: fy(min(max(y, y0), y1))
        s += out
        s.append(f'<rect x="{sx(95):.1f}" y="{sy(415):.1f}" width="{sx(105) - sx(95):.1f}" height="{sy(385) - sy(415):.1f}" '
                 f'fill="#e8f3e8" stroke="#4a4" stroke-dasharray="4,3"/>')
        for pe, ap, inside in pts:
            colour = "#36c" if inside else "#c33"
            s.append(f'<circle cx="{sx(pe):.1f}" cy="{sy(ap):.1f}" r="3.5" fill="{colour}" fill-opacity="0.7"/>')
    s.append("</svg>")
    open(sys.argv[2], "w").write("\n".join(s))
    print(f"{len(rows) - len(bad)} of {len(rows)} runs within the box; wrote {sys.argv[2]}")
    for run, pe, ap, reason in bad:
        print(f"  run {run}: {pe:.2f} x {ap:.2f} km, {reason}")


if __name__ == "__main__":
    main()
