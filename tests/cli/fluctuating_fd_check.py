#!/usr/bin/python3
"""Fluctuating hydrodynamics, the whole step on both paths in the plate cell
of prm/fluctuating_fluid.prm (periodic in x, no-slip plates; cli.fluctuating_
finite_difference): the mean kinetic energy of the FD path (ADI with its
random flux) and of the FE path in trapezoidal + lumped mode (Crank-Nicolson
with its random stress: the same operators, doc/verification.md section 1)
over t in (START, end], which must agree within TOL (relative). With the
walls the projection does not commute with the viscous step, so neither is
at k_B T / 2 per mode exactly; measured 0.2073 and 0.2087 of (k_B T / 2) per
free node and component over t in (0.5, 3], 0.6 % apart.

usage: fluctuating_fd_check.py FD_STATISTICS FE_STATISTICS START TOL"""
import csv, sys

fd, fe, start, tol = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])


def mean_energy(path):
    e = [float(r["kinetic_energy"]) for r in csv.DictReader(open(path)) if float(r["time"]) > start]
    if not e:
        sys.exit(f"{path}: no rows after t = {start}")
    return sum(e) / len(e), len(e)


(e_fd, n_fd), (e_fe, n_fe) = mean_energy(fd), mean_energy(fe)
print(f"mean kinetic energy FD {e_fd:.4e} ({n_fd} steps), FE trapezoidal + lumped {e_fe:.4e} ({n_fe} steps), "
      f"FD / FE - 1 = {e_fd / e_fe - 1:+.4f}")
if e_fe <= 0 or abs(e_fd / e_fe - 1) > tol:
    sys.exit(f"the two paths differ by more than {tol}")
