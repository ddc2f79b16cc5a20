#!/usr/bin/python3
"""The interface study of issue 17 from doc/data/interface_convergence.csv
(bench/interface_convergence): the signed error of k_e against the cell's
exact square array, in % of k_e (the issue's measure) and of k_e - 1 (the
particles' own part), against h/a for each solid element, and the observed
order between successive meshes, p = log2(|e(2h)| / |e(h)|) (meaningless
where the error changes sign). Prints the markdown table of
doc/verification.md and draws doc/figures/interface_convergence.png.

usage: doc/plot_interface_convergence.py [TABLE] [--out FILE.png] [--markdown]"""
import argparse, collections, csv, math, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("table", nargs="?", default=os.path.join(here, "data", "interface_convergence.csv"))
parser.add_argument("--out", default=os.path.join(here, "figures", "interface_convergence.png"))
args = parser.parse_args()
rows = list(csv.DictReader(open(args.table)))


def key(r):
    return r["case"], r["offset"], float(r["k_r"]), round(float(r["phi"]), 4)


series = collections.OrderedDict()  # (case key, element) -> [(h/a, error in % of k_e, error in % of k_e - 1)]
for r in rows:
    k_e, ref = float(r["k_e"]), float(r["k_e_reference"])
    series.setdefault((key(r), r["element"]), []).append(
        (float(r["h_over_a"]), 100 * (k_e - ref) / ref, float(r["error_percent"])))

print("| case | k_r | phi | element | error in k_e at a/4, a/8, a/16 (%) | in k_e - 1 (c) at a/8 (%) | observed order a/8 -> a/16 |")
print("|---|---|---|---|---|---|---|")
for (case, element), points in series.items():
    points.sort(reverse=True)
    errors = [e for _, e, _ in points]
    at_a8 = [e1 for h, _, e1 in points if abs(h - 0.125) < 1e-9]
    order = ""
    if len(points) >= 3 and errors[1] * errors[2] > 0:
        order = f"{math.log2(abs(errors[1]) / abs(errors[2])):.2f}"
    elif len(points) >= 3:
        order = "sign change"
    label = case[0] if case[0] != "offset" else f"offset ({case[1]})"
    a8 = f"{at_a8[0]:+.2f}" if at_a8 else ""
    print(f"| {label} | {case[2]:g} | {case[3]:g} | {element} | " + ", ".join(f"{e:+.2f}" for e in errors) +
          f" | {a8} | {order} |")

# the dilute cells in % of k_e - 1 (that is, of c), the square arrays in % of k_e
panels = [("dilute k_r = 5 (error in c)", lambda c: c[0] == "dilute" and c[2] == 5, 2),
          ("dilute k_r = 40 (error in c)", lambda c: c[0] == "dilute" and c[2] == 40, 2),
          ("square array k_r = 5, phi = 0.50 (error in k_e)", lambda c: c[0] == "square" and c[2] == 5 and c[3] > 0.45, 1),
          ("square array k_r = 10, phi = 0.50 (error in k_e)", lambda c: c[0] == "square" and c[2] == 10 and c[3] > 0.45, 1),
          ("dilute k_r = 5, centre on a mid-line (error in c)", lambda c: c[1] == "midline", 2),
          ("dilute k_r = 5, random offset (error in c)", lambda c: c[1] == "random", 2),
          ("dilute k_r = 0.1 (error in c)", lambda c: c[0] == "dilute" and c[2] == 0.1, 2),
          ("square array k_r = 0.1, phi = 0.50 (error in k_e)", lambda c: c[0] == "square" and c[2] == 0.1 and c[3] > 0.45, 1)]
fig, axes = plt.subplots(4, 2, figsize=(9, 13), sharex=True)
elements = list(dict.fromkeys(r["element"] for r in rows))
for ax, (title, chosen, measure) in zip(axes.flat, panels):
    for i, element in enumerate(elements):
        for (case, e), points in series.items():
            if e == element and chosen(case):
                ax.plot([p[0] for p in points], [p[measure] for p in points], "o-", color=f"C{i}", label=element)
    ax.axhline(0, color="k", lw=0.6)
    for band in (-1, 1):
        ax.axhline(band, color="k", ls=":", lw=0.6)
    ax.set_xscale("log", base=2)
    ax.set_title(title, fontsize=9)
    ax.set_ylabel("error (%)")
    ax.grid(alpha=0.3)
for ax in axes[-1]:
    ax.set_xlabel("h / a")
axes[0][0].legend(fontsize=7)
fig.suptitle("k_e against the cell's exact square array (Perrins), steady, no flow", fontsize=10)
fig.tight_layout()
fig.savefig(args.out, dpi=110)
print("wrote", args.out)
