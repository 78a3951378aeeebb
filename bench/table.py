#!/usr/bin/env python3
"""Turns the output of bench/run_bench.sh (stdin) into the Markdown table of docs/performance.md."""
import re
import sys

rows = {}
for line in sys.stdin:
    m = re.match(r"grit n=(\d+) spheres_per_clump=(\d+) threads=(\d+) .*particle_steps_per_s=(\S+) "
                 r"contacts_per_particle=(\S+) listed_pairs_per_particle=(\S+) .*peak_rss_mb=(\S+)", line)
    if m:
        key = (int(m[1]), int(m[2]), int(m[3]))
        r = rows.setdefault(key, {"rates": [], "contacts": m[5], "listed": m[6], "rss": m[7]})
        r["rates"].append(float(m[4]))
print("| particles | spheres per particle | threads | particle-steps/s (median) | runs | contacts per particle | listed pairs per particle | peak RSS (MB) |")
print("|---:|---:|---:|---:|---|---:|---:|---:|")
for (n, k, t), r in sorted(rows.items()):
    rates = sorted(r["rates"])
    med = rates[(len(rates) - 1) // 2]
    runs = ", ".join("%.2e" % x for x in r["rates"])
    print(f"| {n} | {k} | {t} | {med:.3e} | {runs} | {r['contacts']} | {r['listed']} | {r['rss']} |")
