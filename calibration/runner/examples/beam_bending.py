#!/usr/bin/env python3
"""A worked example of an external simulator for ricecal's command simulator.

ricecal runs it as   python3 beam_bending.py {input} {output}
  {input}  holds {"seed": N, "settings": {...}}: the run's resolved settings
  {output} is where this program writes {"responses": {...}, ...}

The "simulation" is the elastic three-point bending of a round stalk segment
(Euler-Bernoulli, F = 48 E I d / L^3 with I = pi D^4 / 64) plus a small
seed-dependent scatter, standing in for a real DEM code (an EDEM, LIGGGHTS or
Yade script would read the same input and write the same output). Anything
else in the output object (here the force-deflection curve) is kept as the
run's detail. Errors go to stderr with a non-zero exit: ricecal reports the
exit code and the last lines of stderr, retries once, and never invents a
number.
"""
import json
import math
import random
import sys


def main(input_path, output_path):
    with open(input_path) as f:
        run = json.load(f)
    s = run["settings"].get("beam")
    if s is None:
        print("beam_bending.py: the settings have no \"beam\" block", file=sys.stderr)
        return 2
    E, D, L, d = s["E_Pa"], s["diameter_m"], s["span_m"], s["deflection_m"]
    if min(E, D, L, d) <= 0:
        print(f"beam_bending.py: E, D, L and deflection must be positive, got {E}, {D}, {L}, {d}",
              file=sys.stderr)
        return 2
    I = math.pi * D**4 / 64
    stiffness = 48 * E * I / L**3  # N/m
    scatter = 1 + 0.01 * random.Random(run["seed"]).gauss(0, 1)
    curve = [[d * k / 10, stiffness * scatter * d * k / 10] for k in range(11)]
    result = {"responses": {"peak_force_N": curve[-1][1], "stiffness_N_m": stiffness * scatter},
              "curve_m_N": curve}
    with open(output_path, "w") as f:
        json.dump(result, f, allow_nan=False)  # NaN is not JSON: fail here, not in ricecal
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
