#!/usr/bin/python3
"""Effective conductivity without flow (paper Fig. 13) from the tables of
bench/effective_conductivity: (a) the dilute-limit coefficient c against k_r
with 2(k_r - 1)/(k_r + 1); (b) k_e/k_f of the square array at k_r = 5 against
the area fraction, with Perrins et al.'s closed form; below them the errors:
(c) of the dilute cell's k_e - 1 (k_r < 1: the coupled scheme's primal
form, and apart from it the simple scheme) against the cell's exact value (a square
array of period 16d through the plates' images), (d) of the square array's
k_e against Perrins et al."""
import csv, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
fig, ((ax_c, ax_k), (ax_ec, ax_ek)) = plt.subplots(2, 2, figsize=(11, 8.5))
markers = (("coarse", "o"), ("fine", "s"), ("coarse-fd", "x"), ("fine-fd", "+"))
dilute = os.path.join(here, "data", "conductivity_dilute.csv")
if os.path.exists(dilute):
    rows = list(csv.DictReader(open(dilute)))
    k = [0.1 + 0.05 * i for i in range(800)]
    ax_c.plot(k, [2 * (x - 1) / (x + 1) for x in k], "k-", lw=1, label="dilute limit 2(k_r - 1)/(k_r + 1)")
    def series(mesh):
        """The rows of a mesh: the FE coupled scheme (primal form for k_r < 1) and FD as they are, and
        apart from them the FE rows of the simple scheme (k_r < 1) and of the conduction on the fluid's
        gradient (scheme "coupled primal, fluid gradient")."""
        simple = [r for r in rows if r["mesh"] == mesh and r.get("scheme") == "simple" and not mesh.endswith("-fd")]
        fluid = [r for r in rows if r["mesh"] == mesh and r.get("scheme", "").endswith("fluid gradient")]
        return [r for r in rows if r["mesh"] == mesh and r not in simple and r not in fluid], simple, fluid
    for mesh, marker in markers:
        sel, simple, fluid = series(mesh)
        if fluid:
            ax_c.plot([float(r["k_r"]) for r in fluid], [float(r["c"]) for r in fluid], marker, ms=4, mfc="none",
                      color="C8", label="%s, conduction on the fluid gradient" % mesh)
        if sel:
            ax_c.plot([float(r["k_r"]) for r in sel], [float(r["c"]) for r in sel], marker, mfc="none",
                      label="%s (h = %s)" % (mesh, sel[0]["h"]))
        if simple:
            ax_c.plot([float(r["k_r"]) for r in simple], [float(r["c"]) for r in simple], marker, ms=4,
                      label="%s, simple scheme" % mesh)
    ax_c.set_xscale("log")
    ax_c.set_xlabel("k_r")
    ax_c.set_ylabel("c")
    ax_c.set_title("one particle in a 16d x 16d cell (phi = 0.00307)")
    for mesh, marker in markers:
        sel, simple, fluid = series(mesh)
        sel = [r for r in sel if r.get("error_k_e_minus_1_cell_percent")]
        if fluid:
            ax_ec.plot([float(r["k_r"]) for r in fluid], [float(r["error_k_e_minus_1_cell_percent"]) for r in fluid],
                       marker + "--", color="C8", ms=4, mfc="none", label="%s, conduction on the fluid gradient" % mesh)
        if sel:
            ax_ec.plot([float(r["k_r"]) for r in sel], [float(r["error_k_e_minus_1_cell_percent"]) for r in sel],
                       marker + "-", mfc="none", label="%s (h = %s)" % (mesh, sel[0]["h"]))
        if simple:
            ax_ec.plot([float(r["k_r"]) for r in simple], [float(r["error_k_e_minus_1_cell_percent"]) for r in simple],
                       marker + ":", ms=4, label="%s, simple scheme" % mesh)
    ax_ec.set_xscale("log")
    ax_ec.set_xlabel("k_r")
    ax_ec.set_ylabel("error of k_e - 1 against the cell's exact value [%]")
    ax_ec.set_title("dilute cell: the heat the particle carries")
square = os.path.join(here, "data", "conductivity_square.csv")
if os.path.exists(square):
    rows = list(csv.DictReader(open(square)))
    def perrins(phi, kr=5.0):
        T = (1 + kr) / (1 - kr)
        return 1 - 2 * phi / (T + phi - 0.305827 * phi**4 * T / (T * T - 1.402958 * phi**8) - 0.013362 * phi**8 / T)
    p = [0.005 * i for i in range(0, 141)]
    ax_k.plot(p, [perrins(x) for x in p], "k-", lw=1, label="Perrins et al. (1979)")
    for mesh, marker in (("coarse", "o"), ("fine", "s"), ("coarse-fd", "x"), ("fine-fd", "+")):
        sel = [r for r in rows if r["mesh"] == mesh]
        if sel:
            ax_k.plot([float(r["phi"]) for r in sel], [float(r["k_e"]) for r in sel], marker, mfc="none",
                      label="%s (h = %s)" % (mesh, sel[0]["h"]))
            ax_ek.plot([float(r["phi"]) for r in sel], [float(r["error_percent"]) for r in sel], marker + "-",
                       mfc="none", label="%s (h = %s)" % (mesh, sel[0]["h"]))
    ax_ek.set_xlabel("area fraction phi")
    ax_ek.set_ylabel("error of k_e against Perrins et al. [%]")
    ax_ek.set_title("square array, k_r = 5")
random = os.path.join(here, "data", "conductivity_random.csv")
if os.path.exists(random):
    rows = list(csv.DictReader(open(random)))
    beta = 4.0 / 6.0
    p = [0.005 * i for i in range(0, 111)]
    ax_k.plot(p, [(1 + beta * x) / (1 - beta * x) for x in p], "k--", lw=1, label="Maxwell-Garnett (HS lower bound)")
    for mesh, marker in (("coarse", "^"), ("fine", "v"), ("coarse-fd", "1"), ("fine-fd", "2")):
        sel = [r for r in rows if r["mesh"] == mesh]
        if sel:
            ax_k.plot([float(r["phi"]) for r in sel], [float(r["k_e"]) for r in sel], marker, ms=8,
                      label="random, %s (h = %s)" % (mesh, sel[0]["h"]))
if os.path.exists(square) or os.path.exists(random):
    ax_k.set_xlabel("area fraction phi")
    ax_k.set_ylabel("k_e / k_f")
    ax_k.set_title("square and random arrays, k_r = 5")
for ax in (ax_ec, ax_ek):
    ax.axhspan(-1, 1, color="0.92")
    ax.axhline(0, color="k", lw=0.8)
for ax in (ax_c, ax_k, ax_ec, ax_ek):
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
fig.tight_layout()
out = os.path.join(here, "figures", "effective_conductivity.png")
fig.savefig(out, dpi=110)
print("wrote", out)
