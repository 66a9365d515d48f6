#!/usr/bin/env python3
"""Generate the two bundled AML fighter files (data/aircraft/generic-fighter.toml, f4e.toml).

The seed (NASA CR-2583) gives the layout of the AML aircraft tables but no numbers. Both files
are therefore built from a small parametric model, spec aml-combat §10:

  C_D = C_D0(M) + k1(M)·C_L² + k2(M)·max(0, C_L − C_Lb)²      (k2 = 0: the parabolic polar)
  α   = C_L / C_Lα(M)
  n_max  = min(n_struct, C_Lmax(M)·q̄S/W_ref)
  n_sust = n at which afterburner thrust = drag (at W_ref, slats as scheduled, no speed brake)
  T = T_SL,static · σ^x · f(M)  per engine (σ^x above the tropopause continued as σ·σ_11km^(x−1))

Every parameter's provenance is written next to it in the generated file. Run from the
repository root:  python3 data/aircraft/generators/aml_fighters.py
The atmosphere is the 1962/1976 standard below 20 km (spec §4.2 formulas).
"""
import math

G = 32.17  # ft/s², spec §0
LF_ALT = [0, 15000, 30000, 45000, 55000]
LF_MACH = [0.2, 0.5, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 1.8, 2.0, 2.2, 2.4]
TH_ALT = [0, 10000, 20000, 30000, 40000, 50000, 60000]
TH_MACH = [0.2, 0.4, 0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4]
AERO_CL = [round(0.1 * i, 1) for i in range(21)]
AERO_MACH = [0.2, 0.5, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 1.8, 2.0]
LIM_ALT = [5000 * i for i in range(13)]
REC_ALT = [5000 * i for i in range(10)]


def atmosphere(h_ft):
    """(density slug/ft³, speed of sound ft/s, pressure lb/ft²), spec §4.2 (1962 standard)."""
    if h_ft <= 36089.0:
        t = 518.67 - 0.00356616 * h_ft
        rho = 0.0023769 * (t / 518.67) ** 4.2559
    else:
        t = 389.97
        rho = 0.0023769 * (389.97 / 518.67) ** 4.2559 * math.exp(-(h_ft - 36089.0) / 20806.0)
    a = math.sqrt(1.4 * 1716.49 * t)
    return rho, a, rho * 1716.49 * t


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    for i in range(len(xs) - 1):
        if xs[i] <= x <= xs[i + 1]:
            t = (x - xs[i]) / (xs[i + 1] - xs[i])
            return ys[i] + t * (ys[i + 1] - ys[i])


class Model:
    def __init__(self, **kw):
        self.__dict__.update(kw)

    def sigma(self, h):
        return atmosphere(h)[0] / 0.0023769

    def lapse(self, h, x):
        s = self.sigma(h)
        if h <= 36089.0:
            return s ** x
        s11 = self.sigma(36089.0)
        return s11 ** x * (s / s11)

    def thrust(self, kind, h, m):
        if kind == "idle":
            return self.sigma(h) * (self.idle_static - self.idle_ram * m * m)
        t0, x, f = {"mil": (self.mil_static, self.mil_lapse, self.mil_ram),
                    "ab": (self.ab_static, self.ab_lapse, self.ab_ram)}[kind]
        return t0 * self.lapse(h, x) * (1.0 + f[0] * m + f[1] * m * m)

    def cd(self, cl, m, extended):
        cd0 = interp(self.cd0_mach, self.cd0, m) + (self.cd0_ext if extended else 0.0)
        k1 = interp(self.k1_mach, self.k1, m)
        k2 = self.k2_ext if extended else interp(self.k2_mach, self.k2, m)
        clb = self.clb_ext if extended else self.clb
        return cd0 + k1 * cl * cl + k2 * max(0.0, cl - clb) ** 2

    def alpha(self, cl, m, extended):
        a = interp(self.cla_mach, self.cla, m) * (self.cla_ext_ratio if extended else 1.0)
        return cl / a

    def clmax(self, m):
        return interp(self.clmax_mach, self.clmax_v, m)

    def flap(self, m):
        if m >= self.slat_zero:
            return 0.0
        if m <= self.slat_full:
            return 1.0
        return (self.slat_zero - m) / (self.slat_zero - self.slat_full)

    def cd_sched(self, cl, m):
        f = self.flap(m)
        return self.cd(cl, m, False) + f * (self.cd(cl, m, True) - self.cd(cl, m, False))

    def qs(self, h, m):
        rho, a, _ = atmosphere(h)
        v = m * a
        return 0.5 * rho * v * v * self.wing_area

    def n_max(self, h, m):
        return min(self.n_struct, self.clmax(m) * self.qs(h, m) / self.weight)

    def n_sust(self, h, m):
        qs = self.qs(h, m)
        t = self.engines * self.thrust("ab", h, m)
        nmax = self.n_max(h, m)
        if t <= self.cd_sched(0.0, m) * qs:
            return 0.0
        lo, hi = 0.0, nmax
        if t >= self.cd_sched(min(nmax * self.weight / qs, self.clmax(m)), m) * qs:
            return nmax
        for _ in range(60):
            n = 0.5 * (lo + hi)
            if self.cd_sched(n * self.weight / qs, m) * qs < t:
                lo = n
            else:
                hi = n
        return lo

    def recovery(self, h, m):
        """Dive angle (deg) from which a pull-out at min(n_max, 6) g, constant speed, loses
        (H − floor) ft: R(1 − cos γ) = H − floor, R = V²/(g(n − 1)); 90° if never."""
        _, a, _ = atmosphere(h)
        v = m * a
        n = min(self.n_max(h, m), 6.0)
        avail = h - self.recovery_floor_ft
        if avail <= 0.0:
            return 0.0
        if n <= 1.05:
            return 0.0
        r = v * v / (G * (n - 1.0))
        c = 1.0 - avail / r
        if c <= 0.0:
            return 90.0
        return math.degrees(math.acos(c))

    def mach_min(self, h):
        # 1-g stall at W_ref: C_Lmax(M)·q̄S = W (fixed point in M).
        m = 0.3
        for _ in range(50):
            rho, a, _ = atmosphere(h)
            m = math.sqrt(self.weight / (0.5 * rho * a * a * self.wing_area * self.clmax(m)))
        return m

    def mach_max(self, h):
        rho, a, p = atmosphere(h)
        m_q = math.sqrt(2 * self.q_max_psf / (1.4 * p))
        return min(self.mach_limit, m_q)


def fmt(v, d):
    s = f"{v:.{d}f}"
    return "0.0" if float(s) == 0 and d > 0 and s.startswith("-") else s


def row(vals, d):
    return "[" + ", ".join(fmt(v, d) for v in vals) + "]"


def table(name, rows, d, labels, unit, comment):
    out = [f"# {comment}"]
    out.append(f"{name} = [")
    for lab, r in zip(labels, rows):
        out.append(f"  {row(r, d)},  # {unit} {lab}")
    out.append("]")
    return "\n".join(out)


def write(model, path, header, prov):
    m = model
    L = []
    L.append(header.strip())
    L.append("")
    L.append("[aircraft]")
    L.append(f'name = "{m.name}"')
    L.append('model = "aml_fighter"')
    L.append(f'description = "{m.description}"')
    L.append("")
    L.append("[reference]")
    L.append(f'id = "{m.ident}"                 # printed in the column headers')
    L.append(f"wing_area_ft2 = {m.wing_area}       # {prov['wing_area']}")
    L.append(f"engine_count = {m.engines}             # {prov['engines']}")
    L.append(f"weight_lb = {m.weight}          # {prov['weight']}")
    L.append("")
    L.append("[grids]                          # the legacy deck's grids (spec §7.1)")
    L.append(f"lf_alt_ft = {row(LF_ALT, 0)}")
    L.append(f"lf_mach = {row(LF_MACH, 1)}")
    L.append(f"thrust_alt_ft = {row(TH_ALT, 0)}")
    L.append(f"thrust_mach = {row(TH_MACH, 1)}")
    L.append(f"aero_cl = {row(AERO_CL, 1)}")
    L.append(f"aero_mach = {row(AERO_MACH, 1)}")
    L.append(f"limit_alt_ft = {row(LIM_ALT, 0)}")
    L.append(f"recovery_alt_ft = {row(REC_ALT, 0)}")
    L.append('out_of_range = "error"           # leaving a grid stops the run naming the table')
    L.append("")
    L.append("[load_factor]                    # rows: lf_alt_ft; columns: lf_mach")
    L.append(table("max_g", [[m.n_max(h, x) for x in LF_MACH] for h in LF_ALT], 2, LF_ALT, "ft",
                   prov["n_max"]))
    L.append(table("sustained_g", [[m.n_sust(h, x) for x in LF_MACH] for h in LF_ALT], 2, LF_ALT,
                   "ft", prov["n_sust"]))
    L.append("")
    L.append("[thrust]                         # ONE engine, lbf; rows: thrust_alt_ft; columns: thrust_mach")
    for kind, field in [("idle", "idle_lbf"), ("mil", "mil_lbf"), ("ab", "ab_lbf")]:
        L.append(table(field, [[m.thrust(kind, h, x) for x in TH_MACH] for h in TH_ALT], 0, TH_ALT,
                       "ft", prov["thrust_" + kind]))
    L.append("")
    L.append("[aero]                           # rows: aero_cl; columns: aero_mach")
    L.append(table("alpha_retracted_deg", [[m.alpha(c, x, False) for x in AERO_MACH] for c in AERO_CL],
                   3, AERO_CL, "C_L", prov["alpha_r"]))
    L.append(table("alpha_extended_deg", [[m.alpha(c, x, True) for x in AERO_MACH] for c in AERO_CL],
                   3, AERO_CL, "C_L", prov["alpha_e"]))
    L.append(table("cd_retracted", [[m.cd(c, x, False) for x in AERO_MACH] for c in AERO_CL], 5,
                   AERO_CL, "C_L", prov["cd_r"]))
    L.append(table("cd_extended", [[m.cd(c, x, True) for x in AERO_MACH] for c in AERO_CL], 5,
                   AERO_CL, "C_L", prov["cd_e"]))
    L.append("")
    L.append("[limits]")
    L.append(f"# {prov['clmax']}")
    L.append(f"cl_max = {row([m.clmax(x) for x in TH_MACH], 3)}   # on thrust_mach")
    L.append(f"# {prov['mach_min']}")
    L.append(f"mach_min = {row([m.mach_min(h) for h in LIM_ALT], 3)}   # on limit_alt_ft")
    L.append(f"# {prov['mach_max']}")
    L.append(f"mach_max = {row([m.mach_max(h) for h in LIM_ALT], 3)}   # on limit_alt_ft")
    L.append(table("dive_recovery_deg", [[m.recovery(h, x) for x in LF_MACH] for h in REC_ALT], 1,
                   REC_ALT, "ft", prov["recovery"] + " Rows: recovery_alt_ft; columns: lf_mach."))
    L.append("")
    L.append("[speed_brake]")
    L.append(f"# {prov['sbcdr']}")
    L.append(f"cd_increment = {row([interp(m.sb_mach, m.sb_cd, x) for x in TH_MACH], 4)}   # on thrust_mach")
    L.append(f"# {prov['sbdef']}")
    L.append("m0 = { m30 = 1.95, slope_hi_per_ft = 4.00e-5, slope_lo_per_ft = 1.70e-5 }")
    L.append("mm = { m30 = 1.18, slope_hi_per_ft = 4.35e-5, slope_lo_per_ft = 1.60e-5 }")
    L.append("mc = { m30 = 1.27, slope_hi_per_ft = 4.25e-5, slope_lo_per_ft = 1.30e-5 }")
    L.append("fraction_at_mc = 0.5             # spec §4.18 proposal (Figure 5 missing)")
    L.append("")
    L.append(f"[slats]                          # {prov['slats']}")
    L.append(f"full_boundary = [[0.0, {m.slat_full}], [60000.0, {m.slat_full}]]")
    L.append(f"zero_boundary = [[0.0, {m.slat_zero}], [60000.0, {m.slat_zero}]]")
    L.append("")
    L.append("[rates]                          # spec §4.5, inferred from the sample (Figure 11)")
    L.append("p_max_deg_s = 90.0")
    L.append("q_max_deg_s = 25.0")
    L.append("r_max_deg_s = 15.0")
    L.append('rate_filter = "clamp"')
    L.append("tau_s = 0.1")
    for name, rmin, rmax, dev, ao, note in m.weapons:
        L.append("")
        L.append(f"[[weapon]]                       # {note}")
        L.append(f'name = "{name}"')
        L.append(f"range_min_ft = {rmin}")
        L.append(f"range_max_ft = {rmax}")
        L.append(f"dev_max_deg = {dev}")
        L.append(f"ao_max_deg = {ao}")
    open(path, "w").write("\n".join(L) + "\n")


SPEC_WEAPONS = [
    ("W1 gun", 500.0, 3000.0, 20.0, 180.0, "spec §4.6 placeholder 1 (gun-like); meets the sample constraints (i)-(iv)"),
    ("W2 rear-aspect IR missile", 3000.0, 9000.0, 15.0, 30.0, "spec §4.6 placeholder 2 (rear-aspect IR missile-like)"),
    ("W3 longer-range missile", 6000.0, 12000.0, 10.0, 45.0, "spec §4.6 placeholder 3 (longer range)"),
]

generic = Model(
    name="Generic twin-jet fighter (synthetic)", ident="GENF",
    description="SYNTHETIC data, not any real aircraft: the parabolic-polar proposal of spec aml-combat §10, for tests and demos",
    wing_area=500.0, engines=2, weight=38000.0, n_struct=7.5,
    idle_static=500.0, idle_ram=1500.0,
    mil_static=10000.0, mil_lapse=0.8, mil_ram=(-0.3, 0.3),
    ab_static=16000.0, ab_lapse=0.75, ab_ram=(-0.35, 0.5),
    cd0_mach=[0.2, 0.8, 0.9, 1.0, 1.2, 2.0], cd0=[0.020, 0.020, 0.024, 0.040, 0.044, 0.038], cd0_ext=0.0,
    k1_mach=[0.2, 0.8, 1.0, 1.2, 2.0], k1=[0.12, 0.12, 0.15, 0.20, 0.35],
    k2_mach=[0.2, 2.0], k2=[0.0, 0.0], clb=0.0, k2_ext=0.0, clb_ext=0.0,
    cla_mach=[0.2, 0.8, 1.0, 1.2, 2.0], cla=[0.060, 0.064, 0.068, 0.058, 0.036], cla_ext_ratio=1.0,
    clmax_mach=[0.2, 0.6, 0.9, 1.2, 2.4], clmax_v=[1.30, 1.25, 1.05, 0.85, 0.60],
    slat_full=0.0, slat_zero=0.0,
    sb_mach=[0.2, 0.9, 2.4], sb_cd=[0.060, 0.060, 0.030],
    q_max_psf=1800.0, mach_limit=2.2, recovery_floor_ft=2000.0,
    weapons=SPEC_WEAPONS,
)

GENERIC_PROV = dict(
    wing_area="synthetic (a twin-jet fighter's size)",
    engines="synthetic twin-jet",
    weight="synthetic reference (air-combat) weight",
    n_max="n_max = min(7.5 structural, C_Lmax(M)·q̄S/W_ref), spec §10 proposal, synthetic parameters",
    n_sust="n_sust: afterburner thrust = drag at W_ref (spec §10 proposal), capped at n_max",
    thrust_idle="idle = σ·(500 − 1500 M²) lbf per engine (synthetic; negative at high Mach = ram drag)",
    thrust_mil="military = 10,000 lbf·σ^0.8·(1 − 0.3M + 0.3M²) per engine (synthetic turbojet lapse)",
    thrust_ab="afterburner = 16,000 lbf·σ^0.75·(1 − 0.35M + 0.5M²) per engine (synthetic; ram recovery)",
    alpha_r="α = C_L/C_Lα(M), C_Lα = 0.060/0.064/0.068/0.058/0.036 per deg at M 0.2/0.8/1.0/1.2/2.0 (synthetic)",
    alpha_e="no slats: extended = retracted (spec §4.1 step 4)",
    cd_r="C_D = C_D0(M) + k(M)·C_L², C_D0 = 0.020 (M ≤ 0.8) … 0.044 (M 1.2) … 0.038 (M 2), k = 0.12 … 0.35 (synthetic parabolic polar, spec §10)",
    cd_e="no slats: extended = retracted (spec §4.1 step 4)",
    clmax="C_Lmax: 1.30 (M 0.2), 1.25 (0.6), 1.05 (0.9), 0.85 (1.2), 0.60 (2.4), linear between (synthetic)",
    mach_min="min Mach: 1-g stall at W_ref (C_Lmax q̄S = W); unused by the 1975 logic",
    mach_max="max Mach: min(2.2, q̄ = 1800 lb/ft²) (synthetic); unused by the 1975 logic",
    recovery="Dive-recovery angle: the dive angle from which a constant-speed pull-out at min(n_max, 6) g loses the altitude above 2000 ft (synthetic kinematics); 90 = no limit needed.",
    sbcdr="speed-brake ΔC_D at full deflection: 0.060 (M ≤ 0.9) to 0.030 (M 2.4) (synthetic)",
    sbdef="SBDEF lines: the seed's lines (spec §4.18; fitted there for a variable-geometry aircraft)",
    slats="no slats: both boundaries at Mach 0 (always retracted, spec §4.19)",
)

GENERIC_HEADER = """
# SYNTHETIC GENERIC TWIN-JET FIGHTER for AML (seed 002) — NOT data of any real aircraft.
# Built by data/aircraft/generators/aml_fighters.py from the parabolic-polar proposal of spec
# aml-combat §10 (C_D = C_D0(M) + k(M)·C_L², α = C_L/C_Lα(M), n_max = min(n_struct,
# C_Lmax·q̄S/W), n_sust from T = D). Every parameter's provenance is in the comment above its
# table. Units are in the field names; thrust tables are per engine.
"""

f4e = Model(
    name="F-4E-class fighter (public figures)", ident="F-4E",
    description="F-4E-class data built from commonly published figures and the seed's own sample printouts (Figure 11); NOT manufacturer data. Provenance beside each table.",
    wing_area=530.0, engines=2, weight=40870.0, n_struct=7.33,
    idle_static=600.0, idle_ram=2970.0,
    mil_static=11870.0, mil_lapse=0.8, mil_ram=(-0.3, 0.3),
    ab_static=17900.0, ab_lapse=0.75, ab_ram=(-0.376, 0.5016),
    cd0_mach=[0.2, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 2.0], cd0=[0.0224, 0.0224, 0.026, 0.040, 0.0458, 0.0458, 0.044, 0.040], cd0_ext=0.004,
    k1_mach=[0.2, 0.8, 1.0, 1.2, 1.5, 2.0], k1=[0.143, 0.143, 0.16, 0.18, 0.25, 0.36],
    k2_mach=[0.2, 0.8, 1.2, 2.0], k2=[0.474, 0.474, 0.30, 0.20], clb=0.4, k2_ext=0.454, clb_ext=0.6,
    cla_mach=[0.2, 0.8, 0.9, 1.0, 1.1, 1.2, 1.5, 1.8, 2.0], cla=[0.0584, 0.0592, 0.062, 0.065, 0.060, 0.055, 0.045, 0.038, 0.034], cla_ext_ratio=0.99,
    clmax_mach=[0.2, 0.4, 0.6, 0.8, 0.9, 1.0, 1.2, 1.6, 2.0, 2.4], clmax_v=[1.25, 1.22, 1.18, 0.92, 0.88, 0.85, 0.80, 0.70, 0.60, 0.50],
    slat_full=0.6, slat_zero=0.8,
    sb_mach=[0.2, 0.9, 2.4], sb_cd=[0.025, 0.025, 0.015],
    q_max_psf=1906.0, mach_limit=2.23, recovery_floor_ft=2000.0,
    weapons=[
        ("W1 M61A1 gun", 500.0, 3000.0, 20.0, 180.0, "spec §4.6 placeholder 1; the F-4E's internal M61A1 20 mm gun (spec §10) — envelope not a published figure"),
        ("W2 AIM-9 rear aspect", 3000.0, 9000.0, 15.0, 30.0, "spec §4.6 placeholder 2; AIM-9 Sidewinder-like (spec §10) — envelope not a published figure"),
        ("W3 AIM-7", 6000.0, 12000.0, 10.0, 45.0, "spec §4.6 placeholder 3; AIM-7 Sparrow-like (spec §10) — real AIM-7 ranges are longer; placeholder kept for the sample constraints"),
    ],
)

F4E_PROV = dict(
    wing_area="530 ft², the commonly published F-4 wing area (spec §10); reproduces the sample's C_L (spec §9.1 item 9)",
    engines="two General Electric J79-GE-17 turbojets (commonly published, spec §10)",
    weight="40,870 lb: both aircraft's weight inferred from the sample (spec §10, §9.1 item 7)",
    n_max="n_max = min(7.33 g, C_Lmax(M)·q̄S/W_ref): 7.33 g is the commonly quoted F-4 symmetric limit ([UNCERTAIN] in spec §10); C_Lmax below; sample check: 5.46 at M 0.80/18,100 ft and 4.00 at M 0.63/19,900 ft (Figure 11)",
    n_sust="n_sust: afterburner thrust = drag at W_ref with the polar below (spec §10 method); sample for comparison: 3.64 at M 0.80/18,100 ft, 2.49 at M 0.63/19,900 ft",
    thrust_idle="idle = σ·(600 − 2970 M²) lbf per engine: 600 lbf static idle assumed; the ram term calibrated to the sample's two-engine idle thrust −617.8 lb at M 0.63/19,923 ft (Figure 11)",
    thrust_mil="military = 11,870 lbf·σ^0.8·(1 − 0.3M + 0.3M²) per engine: 11,870 lbf J79-GE-17 sea-level static military (commonly published, spec §10 'roughly 11,900'); lapse assumed",
    thrust_ab="afterburner = 17,900 lbf·σ^0.75·(1 − 0.376M + 0.5016M²) per engine: 17,900 lbf J79-GE-17 SL static maximum (spec §10); Mach factor fitted to the sample's 23,474.6 lb for two engines at M 0.80/18,096 ft (Figure 11) and to thrust = zero-lift drag at M 2.2/40,000 ft (published top speed about Mach 2.2 at altitude)",
    alpha_r="α = C_L/C_Lα(M), C_Lα = 0.0592 per deg at M 0.8 from the sample's attacker (C_L 0.885 at α 14.95°, Figure 11 and spec §9.1), 0.0584 at low Mach from the target (C_L 1.09 at 18.67°); the transonic rise and supersonic fall (0.065 at M 1.0 to 0.034 at M 2.0) assumed",
    alpha_e="extended slats: C_Lα 1 % below retracted (assumed; slats mainly raise C_Lmax and cut high-C_L drag)",
    cd_r="C_D = C_D0 + k1·C_L² + k2·max(0, C_L − 0.4)²: C_D0 = 0.0224 subsonic and 0.0458 supersonic (commonly published F-4 zero-lift drag coefficients), k1 = 1/(π·0.8·2.78) = 0.143 (aspect ratio 38.4²/530, e = 0.8 assumed), k2 = 0.474 fitted to the sample attacker's drag 60,246.8 lb at C_L ≈ 0.885, M 0.80 (Figure 11)",
    cd_e="extended: C_D0 + 0.004 + k1·C_L² + 0.454·max(0, C_L − 0.6)², fitted to the sample target's drag 47,119.5 lb at C_L 1.09, M 0.63, idle with full speed brakes (Figure 11)",
    clmax="C_Lmax: 1.18 at M 0.6 and 0.92 at M 0.8 from the sample's n_max (4.00 and 5.46, Figure 11, assumed lift-limited); 1.25 at M 0.2 and the supersonic decrease to 0.50 at M 2.4 assumed",
    mach_min="min Mach: 1-g stall at 40,870 lb (C_Lmax q̄S = W); unused by the 1975 logic",
    mach_max="max Mach: min(2.23, q̄ of 750 KEAS = 1906 lb/ft²): about Mach 2.2 at altitude (spec §10) and the commonly quoted 750 KCAS limit; unused by the 1975 logic",
    recovery="Dive-recovery angle (no public figure): the dive angle from which a constant-speed pull-out at min(n_max, 6) g loses the altitude above 2000 ft (Skyward kinematics); 90 = no limit needed.",
    sbcdr="speed-brake ΔC_D at full deflection 0.025 (M ≤ 0.9) to 0.015 (M 2.4): no public figure; part of the fit to the sample target's idle drag",
    sbdef="SBDEF lines: the seed's lines (spec §4.18); they were fitted for a variable-geometry aircraft, not the F-4E (spec §10) — kept for lack of F-4E data",
    slats="leading-edge maneuvering slats of later F-4Es (spec §10); AML schedules them by Mach: fully out below M 0.6, in above M 0.8 (assumed; the real slats follow α)",
)

F4E_HEADER = """
# F-4E-CLASS FIGHTER for AML (seed 002), built from commonly published public figures and the
# seed's own sample printouts (NASA CR-2583 Figure 11, spec aml-combat §9.1, §10). It is NOT
# manufacturer data: the seed gives no tables for its F-4E, so every table here comes from a
# small model (data/aircraft/generators/aml_fighters.py) whose parameters' provenance is in the
# comment above each table. Re-check against a citable public-domain document before
# drawing conclusions about the real aircraft. Units in the field names; thrust per engine.
"""

if __name__ == "__main__":
    write(generic, "data/aircraft/generic-fighter.toml", GENERIC_HEADER, GENERIC_PROV)
    write(f4e, "data/aircraft/f4e.toml", F4E_HEADER, F4E_PROV)
    for m in (generic, f4e):
        print(m.ident, "n_max(18.1k,0.8)=%.2f" % m.n_max(18096, 0.802), "n_sust=%.2f" % m.n_sust(18096, 0.802),
              "n_max(19.9k,.63)=%.2f" % m.n_max(19923, 0.628), "n_sust=%.2f" % m.n_sust(19923, 0.628),
              "T_AB(18.1k,.8)x2=%.0f" % (2 * m.thrust("ab", 18096, 0.802)),
              "T_idle(19.9k,.63)x2=%.0f" % (2 * m.thrust("idle", 19923, 0.628)))
        # Check M 2.2/40k AB vs drag.
        qs = m.qs(40000, 2.2)
        print("  M2.2/40k: T=%.0f D0=%.0f" % (2 * m.thrust("ab", 40000, 2.2), m.cd_sched(m.weight / qs, 2.2) * qs))
