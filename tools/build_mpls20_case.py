"""Generate the bundled case ``src/offload/data/cases/mpls20.toml`` from the thesis's Table A.3.

Provenance tool: the CSV (copied from the thesis, header says so) is the source of every mass
figure; the choices not published by the thesis are constants below, each with its reason.
Run: ``python tools/build_mpls20_case.py`` (rewrites the TOML; commit the result).
"""

from __future__ import annotations

import csv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TABLE = ROOT / "src/offload/data/mpls20/table_a3_single_body.csv"
OUT = ROOT / "src/offload/data/cases/mpls20.toml"

# --- choices the thesis does not publish (SPEC S1), stated in the case file too ---
INNER_BOTTOM_ABOVE_KEEL = 2.5  # m, typical double bottom of a membrane LNGC
DRAFT = 12.0
COFFERDAM = 3.0  # m between tanks
TANK_L = 38.3
TANK_SHIFT_AFT = 5.5  # m, SPEC S1
SPHERE_D = 40.0
BOX_LENGTH = 276.0  # m: carries the variant's weight (9.949e7 kg + 4 x 9,845 m^3 fresh water) at 12 m


def tank_x(pitch: float, centre: float) -> list[float]:
    return [centre + (i - 1.5) * pitch for i in range(4)][::-1]  # tank1 forward


def rows():
    with TABLE.open() as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    return list(csv.DictReader(lines))


def fmt(v: float) -> str:
    return f"{v:.6g}"


def condition(r: dict, key: str, *, damping=True, fill=True, tol=None, cog_x="\"lcb\"") -> str:
    zg = -float(r["cgz_m"])  # thesis CGz is positive downwards (see the [case] notes)
    s = [f"[vessels.{key}]", f'description = "{r["description"]}"', f'thesis_run = "{r["run"]}"',
         f"mass_kg = {fmt(float(r['mass_kg']))}",
         f"cog_m = [{cog_x}, 0.0, {fmt(zg)}]",
         f"inertia_kg_m2 = [{fmt(float(r['m44_kgm2']))}, {fmt(float(r['m55_kgm2']))}, {fmt(float(r['m66_kgm2']))}]"]
    if tol:
        s.append(f"mass_balance_tolerance = {tol}")
    elif r["rho_tank_kg_m3"]:
        # Table A.3's rigid masses plus our exact chamfered-tank liquid volumes miss the
        # parametric hull's buoyancy by up to 2.2 % (fw70); accepted with a warning
        s.append("mass_balance_tolerance = 0.03")
    if fill and r["rho_tank_kg_m3"]:
        s.append(f"filling = {{ fill_height_m = {fmt(float(r['fill_height_m']))}, "
                 f"density_kg_m3 = {fmt(float(r['rho_tank_kg_m3']))} }}")
    if damping and r["bv44_kgm2_s"]:
        # only the positive Table A.3 coefficient is used: bv33 and bv55 of the filled LNGC are
        # negative in the thesis (they would feed energy in); see docs/damping.md
        vals = {"Heave": r["bv33_kg_s"], "Roll": r["bv44_kgm2_s"], "Pitch": r["bv55_kgm2_s"]}
        good = {k: float(v) for k, v in vals.items() if v and float(v) > 0}
        s.append("viscous_damping = { " + ", ".join(f"{k} = {fmt(v)}" for k, v in good.items()) + " }")
    return "\n".join(s)


def tanks(vessel: str, shape: str, xs: list[float]) -> str:
    out = []
    z0 = -DRAFT + INNER_BOTTOM_ABOVE_KEEL
    for i, x in enumerate(xs, 1):
        out.append(f"[vessels.{vessel}.tanks.tank{i}]")
        if shape == "sphere":
            out.append(f'shape = "sphere"\ndiameter_m = {SPHERE_D}')
        else:
            out.append(f'shape = "prismatic"\nlength_m = {TANK_L}\nbreadth_m = 35.8\nheight_m = 26.1\n'
                       "bottom_chamfer_width_m = 4.65\nbottom_chamfer_height_m = 5.0\n"
                       "top_chamfer_width_m = 4.65\ntop_chamfer_height_m = 8.0")
        out.append(f"position_m = [{x:.3f}, 0.0, {z0:.3f}]")
    return "\n".join(out)


def main(lngc_lcb: float = 0.0) -> None:
    r = rows()
    by_run = {x["run"]: x for x in r}
    parts = [HEADER.strip()]
    parts.append(VESSELS_FLNG.strip())
    parts.append(condition(by_run["39-46"], "flng.conditions.operating", tol=0.03))
    parts.append(VESSELS_LNGC.strip())
    xs = tank_x(TANK_L + COFFERDAM, lngc_lcb - TANK_SHIFT_AFT)
    parts.append(tanks("lngc", "prismatic", xs))
    parts.append(condition(by_run["47"], "lngc.conditions.solid", fill=False))
    for x in r:
        if x["vessel"] == "LNGC" and x["description"].startswith("LNGC fresh water"):
            parts.append(condition(x, f"lngc.conditions.fw{x['fill_percent']}"))
        if x["vessel"] == "LNGC" and x["description"].startswith("LNGC LNG"):
            parts.append(condition(x, f"lngc.conditions.lng{x['fill_percent']}"))
    # geometry variants (thesis section 3.2.3): runs 82 and 83 on a box hull
    parts.append(BOX.strip().format(length=BOX_LENGTH))
    parts.append(tanks("lngc-box", "prismatic", tank_x(TANK_L + COFFERDAM, -TANK_SHIFT_AFT)))
    parts.append(condition(by_run["82"], "lngc-box.conditions.fw30", damping=False, cog_x="0.0"))
    parts.append(BOX_CENTRED.strip().format(length=BOX_LENGTH))
    parts.append(tanks("lngc-box-centred", "prismatic", tank_x(TANK_L + COFFERDAM, 0.0)))
    parts.append(condition(by_run["83"], "lngc-box-centred.conditions.fw30", damping=False, cog_x="0.0"))
    parts.append(MOSS.strip())
    parts.append(tanks("lngc-moss", "sphere", tank_x(SPHERE_D + COFFERDAM, lngc_lcb - TANK_SHIFT_AFT)))
    # run 84: "equivolumetric filling 9800 m3" per sphere; the printed 12.51 m does not hold 9,800 m3
    # in a 40 m sphere (it holds 7,783 m3), so the volume is what the case prescribes
    moss = dict(by_run["84"], rho_tank_kg_m3="")
    parts.append(condition(moss, "lngc-moss.conditions.lng9800")
                 + "\nfilling = { fill_volume_m3 = 9800.0, density_kg_m3 = 435.0 }\nmass_balance_tolerance = 0.03")
    parts.append(STUDIES.strip().format(lng=", ".join(f'"lng{p:02d}"' for p in range(5, 100, 5)),
                                        approach="".join(APPROACH.format(*a) for a in APPROACHES)))
    OUT.write_text("\n\n".join(parts) + "\n")


HEADER = '''
# MPLS20: floating LNG terminal and shuttle carrier of the seed thesis (SPEC S1).
# Generated by tools/build_mpls20_case.py from src/offload/data/mpls20/table_a3_single_body.csv
# (thesis Appendix A, Table A.3). Edit the generator, not this file.
#
# Interpretations (not stated in the thesis):
# - Table A.3's CGz is positive DOWNWARDS from the waterline origin: cog z = -CGz. Evidence: the
#   thesis's beam-sea roll resonances. With z down, the parametric hulls give the LNGC's solid
#   filling 0.43 rad/s (thesis 0.44), its 30 % fresh-water hull roll 0.34 (0.32) and the FLNG 0.57
#   (0.52); with z up the LNGC's GM would be about 10 m and its roll resonance near 0.6 rad/s
#   (tests/integration/test_mpls20_roll_resonance.py checks the z-down figures). The thesis's
#   stability chapter (30 % LNG GM0 4.13 m) does not fit its own RAOs on any one hull: with that
#   GM the 30 % fresh-water hull roll would be near 0.15 rad/s, not 0.32 (docs/mpls20-results.md).
# - Vessel origins on the centreline at the calm waterline: FLNG mid-length of the 360 m hull,
#   LNGC 134.62 m aft of its bow. The rigid CoG x is put above the centre of buoyancy ("lcb").
# - LNGC tanks: inner bottom 2.5 m above keel, 3 m cofferdams, the row shifted 5.5 m aft of a
#   placement symmetric about the centre of buoyancy (SPEC S1).
# - The FLNG's Table A.3 mass (2.677e8 kg) is 2.5 % below rho * 275,087 m^3: kept as published,
#   with mass_balance_tolerance = 0.03 on that condition.
# - Negative viscous damping of the filled LNGC (bv33, bv55 in Table A.3) is not used.

[case]
name = "mpls20"
description = "FLNG terminal and LNG carrier, tandem offloading, thesis reference system MPLS20"
source = "seed thesis, Tables 1.2, 1.3, 3.1, A.3, A.4"
fidelity = "coarse"

[environment]
depth_m = 100.0
water_density_kg_m3 = 998.2
gravity_m_s2 = 9.81

[frequencies]
min_rad_s = 0.1
max_rad_s = 1.6
count = 46

[headings]
step_deg = 5.0
'''

VESSELS_FLNG = '''
[vessels.flng]
description = "FLNG terminal: barge-like hull 360 x 65 x 12 m with wave-flattening bow and 40 m Mooring Bay"
hull = { kind = "flng" }
'''

VESSELS_LNGC = '''
[vessels.lngc]
description = "LNG carrier 282 x 42 x 12 m, four prismatic membrane tanks"
hull = { kind = "lngc" }
'''

BOX = '''
[vessels.lngc-box]
description = "Geometry variant 2: box hull {length:g} x 42 x 12 m, evenly distributed mass, tanks as on the LNGC"
hull = {{ kind = "box", length = {length}, breadth = 42.0, draft = 12.0, depth = 26.0 }}
'''

BOX_CENTRED = '''
[vessels.lngc-box-centred]
description = "Geometry variant 3: box hull {length:g} x 42 x 12 m with the tanks centred"
hull = {{ kind = "box", length = {length}, breadth = 42.0, draft = 12.0, depth = 26.0 }}
'''

MOSS = '''
[vessels.lngc-moss]
description = "LNGC with four spherical MOSS tanks of 40 m diameter (thesis run 84)"
hull = { kind = "lngc" }
'''

# Table A.4's x-distances: 324.62 m is the 10 m gap (180 + 10 + 134.62), 364.62 m 50 m, 414.62 m
# 100 m (its "approach phase" labels are in the reverse order). Coupling points (not published):
# LNGC bow manifold 9.6 m aft of the bow at main-deck level; FLNG loading bridge over the Mooring
# Bay at deck level; side by side, the hull sides amidships at deck level.
STUDIES = '''
[arrangements.approach100]
description = "approach phase I: LNGC 100 m behind the terminal's stern"
bodies = {{ flng = [0.0, 0.0, 0.0], lngc = [-414.62, 0.0, 0.0] }}
thesis_runs = "85"

[arrangements.approach50]
description = "approach phase II: 50 m gap"
bodies = {{ flng = [0.0, 0.0, 0.0], lngc = [-364.62, 0.0, 0.0] }}
thesis_runs = "86"

[arrangements.tandem10]
description = "tandem transfer position: LNGC bow 10 m behind the terminal's stern, inside the Mooring Bay"
bodies = {{ flng = [0.0, 0.0, 0.0], lngc = [-324.62, 0.0, 0.0] }}
thesis_runs = "87 (approach III), 88-106 (transfer)"

[arrangements.side10]
description = "side by side, 10 m between the hull sides, LNGC on the terminal's starboard side"
bodies = {{ flng = [0.0, 0.0, 0.0], lngc = [0.0, -63.5, 0.0] }}
thesis_runs = "107"

{approach}
[transfer.tandem]
arrangement = "tandem10"
description = "tandem transfer phase, 19 LNG fillings 5-95 %"
conditions = {{ flng = "operating", lngc = [{lng}] }}
coupling_points_m = {{ flng = [-200.0, 0.0, 21.0], lngc = [125.0, 0.0, 14.0] }}
operability = {{ limits_m = "x=2 z=5", site = "haltenbanken", sector_deg = [150.0, 210.0] }}

[transfer.side_by_side]
arrangement = "side10"
description = "side by side at 30 % LNG: midship coupling points, gap free surface"
conditions = {{ flng = "operating", lngc = "lng30" }}
coupling_points_m = {{ flng = [0.0, -32.5, 21.0], lngc = [0.0, 21.0, 14.0] }}
gap_line = {{ start_m = [-130.0, -37.5], end_m = [130.0, -37.5], points = 27 }}
'''

# the approach phases: LNGC in ballast (solid) at 100, 50 and 10 m (Table A.4 runs 85-87)
APPROACHES = [("approach100", "approach100", "I"), ("approach50", "approach50", "II"),
              ("approach10", "tandem10", "III, at the 10 m transfer position")]
APPROACH = '''
[transfer.{0}]
arrangement = "{1}"
description = "approach phase {2}, LNGC in ballast (solid)"
conditions = {{ flng = "operating", lngc = "solid" }}
coupling_points_m = {{ flng = [-200.0, 0.0, 21.0], lngc = [125.0, 0.0, 14.0] }}
'''

# Turret mooring of the terminal (thesis section 3.6): fairlead pretensions of Table 3.3's sweep,
# the JONSWAP sea state of the thesis's drift figures
STUDIES += '''
[mooring]
vessel = "flng"
condition = "operating"
pretensions_N = [0.87e6, 1.72e6, 2.96e6]
pretension_kind = "fairlead"
hs_m = 5.5
t0_s = 10.0
gamma = 3.3
damping_ratio = 0.2
'''

if __name__ == "__main__":
    from offload.geometry.hulls import lngc_hull

    # the tank row is placed about the parametric LNGC's centre of buoyancy (standard fidelity)
    main(lngc_lcb=round(lngc_hull("standard").particulars.center_of_buoyancy[0], 2))
