#!/usr/bin/python3
"""running_means_check.py SCRIPT WORKDIR: doc/running_means.py on a
statistics.csv with k_d = t, k_e = 2t, Nu_top = 3 sampled every 0.1: the
trailing-window means and the means since the start are those of a linear
function (exact to round-off), and a table without the columns is refused."""
import csv, os, subprocess, sys

script, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
with open(os.path.join(work, "statistics.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["time", "step", "k_e", "k_d", "c", "Nu_top", "wall_time"])
    for i in range(101):
        w.writerow([i / 10, i, 2 * i / 10, i / 10, 1, 3, 0])
subprocess.run([sys.executable, script, work, "--window", "2", "--start", "5"], check=True)
rows = list(csv.DictReader(open(os.path.join(work, "running_means.csv"))))
expected = [  # (row, column, value)
    (100, "k_d_window_mean", 9.0),       # mean of t over [8, 10]
    (100, "k_e_mean_since_start", 15.0),  # mean of 2t over [5, 10]
    (10, "k_d_window_mean", 0.5),         # the window [0, 1] is cut at t = 0
    (30, "k_d_window_mean", 2.0),
    (60, "k_d_mean_since_start", 5.5),
    (100, "wall_gradient_window_mean", 3.0),
]
for row, column, value in expected:
    found = float(rows[row][column])
    if abs(found - value) > 1e-12:
        sys.exit(f"FAIL: {column} at t = {rows[row]['time']}: {found}, expected {value}")
if rows[40]["k_d_mean_since_start"] != "":
    sys.exit("FAIL: a mean since the start before the start")
with open(os.path.join(work, "statistics.csv"), "w") as f:
    f.write("time,step,kinetic_energy\n0,0,0\n")
if subprocess.run([sys.executable, script, work], capture_output=True).returncode == 0:
    sys.exit("FAIL: a table without k_e, k_d was accepted")
print("PASS: %d checks" % (len(expected) + 2))
