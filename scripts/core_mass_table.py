#!/usr/bin/env python3
"""Mass-property table of ascent_boosters' core stage, as a data book would tabulate it.

The core is ascent_nominal's first stage (14 t dry, 110 t of kerosene/LOX-class propellant)
with its propellant in two tanks instead of one point mass: RP-1 aft (x = 2.5 .. 8.5 m) and
LOX forward (x = 11 .. 19 m), mixture ratio 2.6, both of radius 1.45 m, draining in step.
Under thrust each liquid settles at its tank's aft end, so a tank at fraction f holds a
solid cylinder of its full length times f, from the aft dome up. Printed: the `mass_table`
rows (propellant fraction remaining, mass, CG, inertia about the stage CG) for the YAML.

Run: /usr/bin/python3 scripts/core_mass_table.py
"""

DRY_MASS = 14000.0
DRY_CG_X = 10.0
DRY_IXX, DRY_IYY = 31500.0, 745000.0  # thin shell, about the dry CG
PROPELLANT = 110000.0
MIXTURE = 2.6                           # LOX / RP-1 by mass
RADIUS = 1.45
TANKS = {                               # name: (aft x, length, mass when full)
    "rp1": (2.5, 6.0, PROPELLANT / (1.0 + MIXTURE)),
    "lox": (11.0, 8.0, PROPELLANT * MIXTURE / (1.0 + MIXTURE)),
}


def row(f):
    """Mass, CG x, Ixx, Iyy (about the stage CG) with fraction f of the propellant left."""
    parts = [(DRY_MASS, DRY_CG_X, DRY_IXX, DRY_IYY)]
    for aft, length, full in TANKS.values():
        m = f * full
        if m <= 0.0:
            continue
        h = f * length
        parts.append((m, aft + 0.5 * h, 0.5 * m * RADIUS**2, m * (3 * RADIUS**2 + h**2) / 12.0))
    mass = sum(p[0] for p in parts)
    cg = sum(p[0] * p[1] for p in parts) / mass
    ixx = sum(p[2] for p in parts)
    iyy = sum(p[3] + p[0] * (p[1] - cg) ** 2 for p in parts)
    return mass, cg, ixx, iyy


def main():
    fractions = [i / 10.0 for i in range(11)]
    rows = [row(f) for f in fractions]
    fmt = lambda xs, d: "[" + ", ".join(f"{x:.{d}f}" for x in xs) + "]"
    print("variable: propellant_fraction")
    print("inertia_about: cg")
    print("breakpoints: " + fmt(fractions, 1))
    print("mass_kg: " + fmt([r[0] for r in rows], 1))
    print("cg_x_m: " + fmt([r[1] for r in rows], 4))
    print("Ixx_kg_m2: " + fmt([r[2] for r in rows], 0))
    print("Iyy_kg_m2: " + fmt([r[3] for r in rows], 0))
    print("Izz_kg_m2: " + fmt([r[3] for r in rows], 0))


if __name__ == "__main__":
    main()
