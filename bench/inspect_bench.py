#!/usr/bin/python3
"""`make bench`: the inspector's page (blocksim inspect) of the demo's paper study folder and of a scope of
10^7 rows: the time to write it (the best of 3 runs of the whole command), its size, and the time until
headless Chromium has drawn it (performance.now() when the page's first panels are drawn, from the start of
the navigation: reading and parsing the file, decoding, drawing). Writes Google Benchmark-shaped JSON for
bench_report (bench/targets.yaml, section inspect).

usage: inspect_bench.py --build BUILD_DIR --json OUT.json [--study-dir out/paper]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from selenium import webdriver
from selenium.webdriver.chrome.service import Service

ap = argparse.ArgumentParser()
ap.add_argument("--build", required=True)
ap.add_argument("--json", required=True)
ap.add_argument("--study-dir", default="out/paper")
a = ap.parse_args()
blocksim = os.path.join(a.build, "bin", "blocksim")
tmp = tempfile.mkdtemp(prefix="inspect_bench_")

study = a.study_dir
if not os.path.isdir(study):  # no `make demo` yet: the quick study, which has the same runs
    study = os.path.join(tmp, "paper")
    subprocess.run([blocksim, "study", "diagrams/puma560/paper_study.yaml", "--quick", "-q", "--out", study], check=True)

big = os.path.join(tmp, "big")
os.makedirs(big)
n = 10_000_000
t = np.arange(n) * 1e-6
with open(os.path.join(big, "scope.csv"), "w") as f:
    f.write("t,y[V]\n")
    np.savetxt(f, np.column_stack([t, np.sin(1e2 * t) + 0.01 * np.sin(7e4 * t)]), fmt="%.17g", delimiter=",")

options = webdriver.ChromeOptions()
for o in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1600,1000"):
    options.add_argument(o)
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
results = []
try:
    for name, path in (("study folder", study), ("10^7-row scope", big)):
        page = os.path.join(tmp, name.replace(" ", "_").replace("^", "") + ".html")
        best = float("inf")
        for _ in range(3):
            start = time.perf_counter()
            subprocess.run([blocksim, "inspect", path, "-o", page], check=True, stdout=subprocess.DEVNULL)
            best = min(best, time.perf_counter() - start)
        draws = []
        for _ in range(3):
            driver.get("file://" + page)
            for _ in range(600):
                ms = driver.execute_script("return window.inspectorReadyMs")
                if ms is not None:
                    break
                time.sleep(0.05)
            draws.append(ms / 1000.0)
        size = os.path.getsize(page) / 1e6
        results.append({"name": name, "write_s": best, "size_mb": size, "draw_s": min(draws)})
        print("%-16s write %.2f s, %.1f MB, drawn in %.2f s" % (name, best, size, min(draws)))
finally:
    driver.quit()
    subprocess.run(["rm", "-rf", tmp])
with open(a.json, "w") as f:
    json.dump({"benchmarks": results}, f, indent=1)
