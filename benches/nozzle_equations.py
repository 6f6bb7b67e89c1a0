"""Writes models/nozzle200.toml: the built-in `nozzle` (fixed outer wall, one conductivity per
layer) written as equations with N nodes per capacitive layer, 2N states along one chain, for
the size measurement of benches/README.md (section 4). Run from the project root:

    python3 benches/nozzle_equations.py 100 > models/nozzle200.toml
"""

import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
out = []
w = out.append
w(f"# The built-in nozzle (MODELS.md section 3; fixed outer wall, per-layer conductivities) with {n}")
w(f"# nodes per capacitive layer, written as equations by benches/nozzle_equations.py {n}.")
w(f'name = "nozzle{2 * n}"')
w(f'description = "five-layer nozzle wall, {n} finite volumes in each of layers 2 and 4, as equations"')
w("breakpoints = [\"t1\"]")
w("")
w("[states]")
for layer in (2, 4):
    for m in range(1, n + 1):
        w(f'T{layer}_{m} = {{ value = 293.15, unit = "K", description = "temperature of node {m} of layer {layer}" }}')
w("")
w("[parameters]")
for name, value, unit in [("k1", 13.0, "W/(m K)"), ("k2", 57.0, "W/(m K)"), ("k4", 2.0, "W/(m K)"),
                          ("k5", 11.4, "W/(m K)"), ("R3", 7.4074e-4, "K/W"), ("rho2", 8900.0, "kg/m^3"),
                          ("c2", 380.0, "J/(kg K)"), ("rho4", 5700.0, "kg/m^3"), ("c4", 460.0, "J/(kg K)")]:
    w(f'{name} = {{ value = {value}, unit = "{unit}" }}')
w("")
w("[constants]")
for name, value in [("l1", 3e-3), ("l2", 30e-3), ("l4", 8e-3), ("l5", 3e-3), ("A", 0.1), ("T_start", 293.15),
                    ("T_fire", 1273.15), ("t1", 1.0), ("To", 293.15), ("N", float(n))]:
    w(f"{name} = {value}")
w("")
w("[variables]")
w('Ti = "T_start + (T_fire - T_start)*if(t >= t1, 1, t/t1)"')
w('h2 = "l2/(2*N)/(k2*A)"')
w('h4 = "l4/(2*N)/(k4*A)"')
w('cap2 = "rho2*c2*(A*l2/N)"')
w('cap4 = "rho4*c4*(A*l4/N)"')
w('q_in = "(Ti - T2_1)/(l1/(k1*A) + h2)"')
for layer, h in ((2, "h2"), (4, "h4")):
    for m in range(1, n):
        w(f'q{layer}_{m} = "(T{layer}_{m} - T{layer}_{m + 1})/(2*{h})"')
w(f'q_mid = "(T2_{n} - T4_1)/(h2 + R3 + h4)"')
w(f'q_out = "(T4_{n} - To)/(h4 + l5/(k5*A))"')
w("")
w("[equations]")
for layer, cap in ((2, "cap2"), (4, "cap4")):
    for m in range(1, n + 1):
        before = ("q_in" if layer == 2 else "q_mid") if m == 1 else f"q{layer}_{m - 1}"
        after = ("q_mid" if layer == 2 else "q_out") if m == n else f"q{layer}_{m}"
        w(f'T{layer}_{m} = "({before} - {after})/{cap}"')
w("")
w("[outputs]")
for layer in (2, 4):
    total = " + ".join(f"T{layer}_{m}" for m in range(1, n + 1))
    w(f'T{layer} = "({total})/N"')
print("\n".join(out))
