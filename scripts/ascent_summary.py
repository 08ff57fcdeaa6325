#!/usr/bin/env python3
"""The summary of an ascent run: reads the master's CSV (`arcc run ... --out out/ascent.csv`),
prints a table and writes `<out>_summary.json`, `<out>_path.svg` (the Mach-altitude path
over lines of constant dynamic pressure, and Isp and thrust augmentation against Mach) and
`<out>_climb.svg` (the powered flight in air against time).

Standard library only, so that the README's first command needs no Python packages.

Integrals are trapezoids over the CSV rows (0.5 s apart with `--output-interval 0.5`): the
losses are integrated at that spacing, which changes them by well under 1 % against 0.1 s
(the accelerations vary on the time scale of the guidance's 1-4 s loops).

Losses along the path, with the Earth-relative speed V, flight-path angle gamma, mass m,
thrust T along the body axis at angle of attack alpha to the velocity, drag D and local
gravity g = GM/r^2 (Eq. 1.1 of Wiesel, *Spaceflight Dynamics*, 1997, ch. 8: the speed
equation dV/dt = T cos(alpha)/m - D/m - g sin(gamma), so T/m integrates to the speed gained
plus the three losses):
- gravity loss: integral of g sin(gamma) dt;
- drag loss: integral of D/m dt;
- steering loss: integral of (T/m)(1 - cos(alpha)) dt.
"""

import csv
import json
import math
import sys
from pathlib import Path

GM_M3_S2 = 3.986004418e14
EQUATORIAL_RADIUS_M = 6378137.0
G0_M_S2 = 9.80665
ENGINE_PHASES = {0: "ejector", 1: "ram", 2: "scram", 3: "rocket"}
GUIDANCE_PHASES = ["takeoff roll", "rotation", "climb", "constant-q", "transition",
                   "rocket ascent", "coast", "insertion", "done"]

# U.S. Standard Atmosphere 1976 below 86 km (NOAA-S/T 76-1562, table 4): base geopotential
# height (m), base temperature (K), lapse rate (K/m), base pressure (Pa).
LAYERS = [(0.0, 288.15, -0.0065, 101325.0), (11000.0, 216.65, 0.0, 22632.06),
          (20000.0, 216.65, 0.001, 5474.889), (32000.0, 228.65, 0.0028, 868.0187),
          (47000.0, 270.65, 0.0, 110.9063), (51000.0, 270.65, -0.0028, 66.93887),
          (71000.0, 214.65, -0.002, 3.956420)]
R_AIR = 287.053
R0_M = 6356766.0


def pressure_pa(z_m):
    """USSA 1976 pressure at geometric altitude z (m), 0-86 km."""
    h = R0_M * z_m / (R0_M + z_m)
    base = [l for l in LAYERS if l[0] <= h][-1]
    hb, tb, lapse, pb = base
    if lapse == 0.0:
        return pb * math.exp(-G0_M_S2 * (h - hb) / (R_AIR * tb))
    return pb * ((tb + lapse * (h - hb)) / tb) ** (-G0_M_S2 / (R_AIR * lapse))


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return rows


def col(rows, name, default=None):
    if name not in rows[0]:
        if default is None:
            sys.exit(f"the results have no column {name}")
        return [default] * len(rows)
    return [float(r[name]) for r in rows]


def summarize(rows):
    t = col(rows, "time")
    m = col(rows, "vehicle_dynamics.mass_kg")
    v = col(rows, "vehicle_dynamics.speed_m_s")
    gam = col(rows, "vehicle_dynamics.flight_path_angle_rad")
    alt = col(rows, "vehicle_dynamics.altitude_m")
    mach = col(rows, "vehicle_dynamics.mach")
    q = col(rows, "vehicle_dynamics.dynamic_pressure_pa")
    alpha = col(rows, "vehicle_dynamics.alpha_rad")
    nz = col(rows, "vehicle_dynamics.load_factor")
    lox = col(rows, "vehicle_dynamics.lox_remaining_kg", 0.0)
    lh2 = col(rows, "vehicle_dynamics.lh2_remaining_kg", 0.0)
    thrust = col(rows, "engine.thrust_axial_n")
    drag = col(rows, "aerodynamics.drag_n")
    eph = col(rows, "engine.operating_phase", 3.0)
    gph = col(rows, "guidance.phase")
    n = len(rows)
    losses = {"gravity_m_s": 0.0, "drag_m_s": 0.0, "steering_m_s": 0.0}
    by_phase = {}
    for k in range(1, n):
        dt = t[k] - t[k - 1]

        def mid(f):
            return 0.5 * (f(k) + f(k - 1))

        g = mid(lambda i: GM_M3_S2 / (EQUATORIAL_RADIUS_M + alt[i]) ** 2)
        a_thrust = mid(lambda i: thrust[i] / m[i])
        if gph[k] >= 2:  # in flight (the runway's normal force carries the weight)
            losses["gravity_m_s"] += g * mid(lambda i: math.sin(gam[i])) * dt
        losses["drag_m_s"] += mid(lambda i: drag[i] / m[i]) * dt
        losses["steering_m_s"] += mid(lambda i: thrust[i] / m[i] * (1 - math.cos(alpha[i]))) * dt
        if thrust[k - 1] > 0.0:
            name = ENGINE_PHASES.get(int(eph[k - 1]), str(eph[k - 1]))
            p = by_phase.setdefault(name, {"time_s": 0.0, "dv_m_s": 0.0, "propellant_kg": 0.0})
            p["time_s"] += dt
            p["dv_m_s"] += a_thrust * dt
            p["propellant_kg"] += m[k - 1] - m[k]
    transition = next((k for k in range(n) if gph[k] >= 4), None)
    gross = m[0]
    used = m[0] - m[-1]
    inflight = [k for k in range(n) if q[k] > 1e3]
    return {
        "stop_time_s": t[-1],
        "mission_complete": gph[-1] >= 8,
        "gross_mass_kg": gross,
        "propellant_used_kg": used,
        "lox_used_kg": lox[0] - lox[-1],
        "lh2_used_kg": lh2[0] - lh2[-1],
        "propellant_left_kg": col(rows, "vehicle_dynamics.propellant_remaining_kg")[-1],
        "propellant_mass_fraction_used": used / gross,
        "engine_phases": by_phase,
        "transition_mach": mach[transition] if transition is not None else None,
        "transition_altitude_m": alt[transition] if transition is not None else None,
        "max_dynamic_pressure_pa": max(q),
        "max_load_factor": max(nz),
        "max_axial_load_factor": max(thrust[k] / (m[k] * G0_M_S2) for k in range(n)),
        "max_abs_alpha_above_1kpa_deg": max((abs(alpha[k]) for k in inflight), default=0.0)
        * 180 / math.pi,
        "insertion_orbit": {
            "periapsis_altitude_m": col(rows, "vehicle_dynamics.periapsis_altitude_m")[-1],
            "apoapsis_altitude_m": col(rows, "vehicle_dynamics.apoapsis_altitude_m")[-1],
            "j2_periapsis_altitude_m": col(rows, "vehicle_dynamics.j2_periapsis_altitude_m", float("nan"))[-1],
            "j2_apoapsis_altitude_m": col(rows, "vehicle_dynamics.j2_apoapsis_altitude_m", float("nan"))[-1],
            "inclination_deg": col(rows, "vehicle_dynamics.inclination_rad")[-1] * 180 / math.pi,
        },
        "losses": losses,
    }


def polyline(points, sx, sy, colour, width=1.5, dash=""):
    d = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in points)
    extra = f' stroke-dasharray="{dash}"' if dash else ""
    return (f'<polyline fill="none" stroke="{colour}" stroke-width="{width}"{extra} '
            f'points="{d}"/>')


def nice_step(span, n=6):
    """The tick step 1, 2, 2.5 or 5 times a power of ten that cuts `span` into about `n`."""
    raw = span / n
    mag = 10 ** math.floor(math.log10(raw))
    return next(m * mag for m in (1, 2, 2.5, 5, 10) if m * mag >= raw * 0.999)


def nice_range(lo, hi, step=None):
    """(lo, hi) widened to whole ticks, and the tick step (`nice_step` unless given)."""
    if hi - lo < 1e-12:
        lo, hi = lo - 1, hi + 1
    step = step or nice_step(hi - lo)
    return (math.floor(lo / step + 1e-9) * step, math.ceil(hi / step - 1e-9) * step), step


def panel(x0, y0, w, h, xr, yr, xlabel, ylabel, title, xstep=None, ystep=None, ynames=None):
    """A framed panel at (x0, y0), w x h px, over ranges xr and yr widened to whole ticks
    (`nice_range`): its SVG elements (frame, light grid at the ticks, title, axis labels) and
    the two scale functions from data to px. `ynames` names the y ticks of a panel of states
    (tick k is ynames[k] where there is one)."""
    xr, xs = nice_range(*xr, xstep)
    yr, ys = nice_range(*yr, ystep)
    sx = lambda x: x0 + (x - xr[0]) / (xr[1] - xr[0]) * w
    sy = lambda y: y0 + h - (y - yr[0]) / (yr[1] - yr[0]) * h
    def label(v, step):
        v = 0.0 if abs(v) < 1e-9 * step else v
        decimals = max(0, -math.floor(math.log10(step) + 1e-9))
        if step * 10 ** decimals % 1 > 1e-6:
            decimals += 1  # 2.5 x 10^k
        return f"{v:.{decimals}f}"

    def ticks(r, step):
        n = round((r[1] - r[0]) / step)
        return [r[0] + i * step for i in range(n + 1)]

    def ytext(yv):
        k = round(yv)
        if ynames is not None and abs(yv - k) < 1e-9 and 0 <= k < len(ynames):
            return ynames[k]
        return label(yv, ys)

    ylabels = [(yv, ytext(yv)) for yv in ticks(yr, ys)]
    # The axis title clears the longest tick label (about 6.5 px a character at 11 px).
    ly = x0 - 16 - 6.5 * max(len(t) for _, t in ylabels)
    out = [f'<text x="{x0 + w / 2}" y="{y0 - 8}" text-anchor="middle" font-size="14">{title}</text>',
           f'<text x="{x0 + w / 2}" y="{y0 + h + 34}" text-anchor="middle" font-size="12">{xlabel}</text>',
           f'<text x="{ly:.1f}" y="{y0 + h / 2}" text-anchor="middle" font-size="12" '
           f'transform="rotate(-90 {ly:.1f} {y0 + h / 2})">{ylabel}</text>']
    for xv in ticks(xr, xs):
        out.append(f'<line x1="{sx(xv):.1f}" y1="{y0}" x2="{sx(xv):.1f}" y2="{y0 + h}" stroke="#e4e4e4"/>')
        out.append(f'<text x="{sx(xv):.1f}" y="{y0 + h + 16}" text-anchor="middle" font-size="11">'
                   f'{label(xv, xs)}</text>')
    for yv, text in ylabels:
        out.append(f'<line x1="{x0}" y1="{sy(yv):.1f}" x2="{x0 + w}" y2="{sy(yv):.1f}" stroke="#e4e4e4"/>')
        out.append(f'<text x="{x0 - 6}" y="{sy(yv) + 4:.1f}" text-anchor="end" font-size="11">{text}</text>')
    out.append(f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#444"/>')
    return out, sx, sy


def path_svg(rows):
    mach = col(rows, "vehicle_dynamics.mach")
    alt = col(rows, "vehicle_dynamics.altitude_m")
    q = col(rows, "vehicle_dynamics.dynamic_pressure_pa")
    isp = col(rows, "engine.specific_impulse_s")
    aug = col(rows, "engine.thrust_augmentation", 0.0)
    thrust = col(rows, "engine.thrust_axial_n")
    air = [k for k in range(len(rows)) if q[k] > 1e3 and thrust[k] > 0 and mach[k] > 0.05]
    m_max = max(12.0, math.ceil(max((mach[k] for k in air), default=10.0)))
    parts = ['<svg xmlns="http://www.w3.org/2000/svg" width="1500" height="440" '
             'font-family="sans-serif">', '<rect width="1500" height="440" fill="white"/>']
    out, sx, sy = panel(70, 40, 380, 340, (0, m_max), (0, 60), "Mach", "altitude (km)",
                        "Path over lines of constant q")
    parts += out
    for qk, dash in [(10, "2,3"), (25, "6,3"), (50, ""), (100, "8,3,2,3")]:
        pts = []
        for zi in range(0, 601):
            z = zi * 100.0
            mq = math.sqrt(2 * qk * 1e3 / (1.4 * pressure_pa(z)))
            if mq <= m_max:
                pts.append((mq, z / 1e3))
        parts.append(polyline(pts, sx, sy, "#999", 1.0, dash))
        if pts:
            parts.append(f'<text x="{sx(pts[-1][0]) + 3:.1f}" y="{sy(pts[-1][1]) + 12:.1f}" '
                         f'font-size="10" fill="#666">{qk} kPa</text>')
    path = [(mach[k], alt[k] / 1e3) for k in range(len(rows)) if mach[k] <= m_max and alt[k] < 6e4]
    parts.append(polyline(path, sx, sy, "#c33", 2.0))
    for x0, ys, ylabel, title in [
        (570, [isp[k] for k in air], "Isp (s)", "Isp along the path (q > 1 kPa)"),
        (1070, [aug[k] for k in air], "thrust augmentation",
         "Thrust over the rockets alone (q > 1 kPa)"),
    ]:
        lo, hi = (min(ys), max(ys)) if ys else (0.0, 1.0)
        out, sx2, sy2 = panel(x0, 40, 380, 340, (0, m_max), (lo, hi), "Mach", ylabel, title)
        parts += out
        parts.append(polyline([(mach[k], y) for k, y in zip(air, ys)], sx2, sy2, "#c33", 1.5))
    parts.append("</svg>")
    return "\n".join(parts)


#: The states of the phase panels, by their numbers: the engine's `operating_phase`
#: (docs/engine.md) and the guidance's `phase` (src/guidance/io.rs).
PHASE_NAMES = {
    "engine phase": ["ejector", "ram", "scram", "rocket"],
    "guidance phase": ["roll", "rotation", "climb-out", "constant q", "pull-up", "PEG", "coast",
                       "insertion", "done"],
}


def climb_svg(rows):
    """The powered flight in air (until q stays below 1 kPa, plus a tenth), against time:
    altitude, Mach, q, Isp, thrust and augmentation, both tanks, and the two phases."""
    t = col(rows, "time")
    q = col(rows, "vehicle_dynamics.dynamic_pressure_pa")
    last = max((k for k in range(len(rows)) if q[k] > 1e3), default=len(rows) - 1)
    end = min(len(rows) - 1, int(last * 1.1) + 1)
    t_end = t[end]
    series = [
        ("altitude (km)", [a / 1e3 for a in col(rows, "vehicle_dynamics.altitude_m")]),
        ("Mach", col(rows, "vehicle_dynamics.mach")),
        ("q (kPa)", [x / 1e3 for x in q]),
        ("Isp (s)", col(rows, "engine.specific_impulse_s")),
        ("thrust (MN)", [x / 1e6 for x in col(rows, "engine.thrust_axial_n")]),
        ("thrust augmentation", col(rows, "engine.thrust_augmentation", 0.0)),
        ("LOX left (t)", [x / 1e3 for x in col(rows, "vehicle_dynamics.lox_remaining_kg", 0.0)]),
        ("LH2 left (t)", [x / 1e3 for x in col(rows, "vehicle_dynamics.lh2_remaining_kg", 0.0)]),
        ("engine phase", col(rows, "engine.operating_phase", 3.0)),
        ("guidance phase", col(rows, "guidance.phase")),
    ]
    w, h, cols = 420, 170, 2
    n_rows = (len(series) + 1) // cols
    width, height = cols * (w + 110) + 10, n_rows * (h + 70) + 40
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif">',
             f'<rect width="{width}" height="{height}" fill="white"/>',
             f'<text x="{width / 2}" y="22" text-anchor="middle" font-size="15">The climb in air: 0 to {t_end:.0f} s</text>']
    for i, (label, ys) in enumerate(series):
        x0 = 80 + (i % cols) * (w + 110)  # room for the phase names
        y0 = 50 + (i // cols) * (h + 70)
        seg = ys[: end + 1]
        names = PHASE_NAMES.get(label)
        out, sx, sy = panel(x0, y0, w, h, (0, t_end), (min(seg), max(seg)), "time (s)", "", label,
                            ystep=1 if names else None, ynames=names)
        parts += [o for o in out if "rotate" not in o]
        parts.append(polyline(list(zip(t[: end + 1], seg)), sx, sy, "#c33", 1.4))
    parts.append("</svg>")
    return "\n".join(parts)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: ascent_summary.py RESULTS.csv")
    src = Path(sys.argv[1])
    rows = load(src)
    s = summarize(rows)
    stem = src.with_suffix("")
    Path(f"{stem}_summary.json").write_text(json.dumps(s, indent=2) + "\n")
    Path(f"{stem}_path.svg").write_text(path_svg(rows))
    Path(f"{stem}_climb.svg").write_text(climb_svg(rows))
    o = s["insertion_orbit"]
    print(f"{src}: {'orbit' if s['mission_complete'] else 'NO ORBIT'} at t = {s['stop_time_s']:.1f} s: "
          f"lowest x highest altitude under J2 {o['j2_periapsis_altitude_m'] / 1e3:.2f} x "
          f"{o['j2_apoapsis_altitude_m'] / 1e3:.2f} km (osculating {o['periapsis_altitude_m'] / 1e3:.2f} x "
          f"{o['apoapsis_altitude_m'] / 1e3:.2f} km)")
    print(f"  propellant used {s['propellant_used_kg'] / 1e3:.1f} t of {s['gross_mass_kg'] / 1e3:.0f} t gross "
          f"(fraction {s['propellant_mass_fraction_used']:.3f}; LOX {s['lox_used_kg'] / 1e3:.1f} t, "
          f"LH2 {s['lh2_used_kg'] / 1e3:.1f} t), {s['propellant_left_kg'] / 1e3:.1f} t left")
    print(f"  {'engine phase':12} {'time (s)':>9} {'dv (m/s)':>9} {'propellant (t)':>15}")
    for name, p in s["engine_phases"].items():
        print(f"  {name:12} {p['time_s']:9.1f} {p['dv_m_s']:9.0f} {p['propellant_kg'] / 1e3:15.1f}")
    if s["transition_mach"] is not None:
        print(f"  transition at Mach {s['transition_mach']:.2f}, {s['transition_altitude_m'] / 1e3:.1f} km")
    print(f"  max q {s['max_dynamic_pressure_pa'] / 1e3:.1f} kPa, max axial load "
          f"{s['max_axial_load_factor']:.2f} g (all forces {s['max_load_factor']:.2f} g), "
          f"max |alpha| above 1 kPa {s['max_abs_alpha_above_1kpa_deg']:.1f} deg")
    l = s["losses"]
    print(f"  losses: gravity {l['gravity_m_s']:.0f} m/s, drag {l['drag_m_s']:.0f} m/s, "
          f"steering {l['steering_m_s']:.0f} m/s")
    print(f"  wrote {stem}_summary.json, {stem}_path.svg and {stem}_climb.svg")


if __name__ == "__main__":
    main()
