#!/usr/bin/python3
"""The inspector's page in a real headless Chromium (Debian's chromium, chromium-driver, python3-selenium).

Builds three runs, writes their page with `blocksim inspect`, opens it from disk and checks, with the mouse
where it can: the tree lists every scope column; ticking a signal adds its line and unticking removes it; a
drag-zoom gives every panel the same new x-range and a double-click resets them; the cursor readout is the
CSV's value at the cursor's time; the compare view fails exactly the one signal made to differ beyond the
tolerance, and says when two runs have no signal in common; the browser logs no error. Then `--serve`: the
page over HTTP fetches a zoomed window at full resolution, paths out of the served folders (`..`, absolute,
percent-encoded) are refused, a port in use is exit 2, SIGTERM stops it. Screenshots go to OUT_DIR (look
at them).

usage: browser_test.py BLOCKSIM OUT_DIR
"""
import http.client
import math
import os
import re
import signal
import socket
import subprocess
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.support.ui import Select

BLOCKSIM, OUT = sys.argv[1], sys.argv[2]
FAILURES = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


def write_scope(path, header, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(repr(float(v)) for v in r) + "\n")


# ---- the runs: B is A with v moved by 0.1 (beyond any tolerance) and x by 1e-9 (within) ----
N = 400
T = [0.01 * k for k in range(N)]
runs = {}
for name, dv, dx in (("runA", 0.0, 0.0), ("runB", 0.1, 1e-9)):
    sig = [[t, math.sin(t) + dx, math.cos(3 * t) + dv, 1.0 if t >= 1 else 0.0] for t in T]
    other = [[t, t * t] for t in T]
    runs[name] = {"sig": (["t", "x[m]", "v[m/s]", "u"], sig), "other": (["t", "w (N)"], other)}
runs["runC"] = {"zz": (["t", "only_here"], [[t, 1.0] for t in T])}

data = os.path.join(OUT, "runs")
for run, scopes in runs.items():
    for scope, (header, rows) in scopes.items():
        write_scope(os.path.join(data, run, scope + ".csv"), header, rows)
page = os.path.join(OUT, "inspector.html")
r = subprocess.run([BLOCKSIM, "inspect", os.path.join(data, "runA"), os.path.join(data, "runB"),
                    os.path.join(data, "runC"), "-o", page], capture_output=True, text=True)
check(r.returncode == 0, "blocksim inspect writes the page (" + r.stderr.strip() + ")")
if r.returncode != 0:
    sys.exit(1)


def split_unit(h):
    m = re.match(r"^(.*?)\s*(?:\[([^\]]*)\]|\(([^)]*)\))$", h)
    if not m:
        return h, ""
    return m.group(1), m.group(2) if m.group(2) is not None else m.group(3)


def csv_value_at(run, scope, column, t):
    """The last row at or before t (what the scope held then)."""
    header, rows = runs[run][scope]
    c = [split_unit(h)[0] for h in header].index(column)
    best = None
    for row in rows:
        if row[0] <= t + 1e-12:
            best = row[c]
    return best


options = webdriver.ChromeOptions()
for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1400,1000",
          "--allow-file-access-from-files"):
    options.add_argument(a)
options.binary_location = "/usr/bin/chromium"
options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
js = driver.execute_script
try:
    driver.get("file://" + os.path.abspath(page))
    for _ in range(100):
        if js("return !!window.inspector"):
            break
        time.sleep(0.05)
    check(js("return !!window.inspector"), "the page starts")

    # ---- the tree lists every scope column, with its unit ----
    listed = set(tuple(x) for x in js("""
      return [...document.querySelectorAll('#tree input[type=checkbox]')].map(b => {
        const scope = b.closest('details'), run = scope.parentElement.closest('details');
        return [run.dataset.run, scope.querySelector('summary').firstChild.textContent.trim(),
                b.parentElement.textContent.trim()];
      });"""))
    expected = set()
    for run, scopes in runs.items():
        for scope, (header, _) in scopes.items():
            for h in header[1:]:
                n, u = split_unit(h)
                expected.add((run, scope, n + (" [" + u + "]" if u else "")))
    check(listed == expected, "the tree lists every scope column: %s" % sorted(listed ^ expected))

    def box(run, scope, column):
        sid = next(s["id"] for s in js("return inspector.signals()")
                   if s["run"] == run and s["scope"] == scope and s["name"] == column)
        return sid, driver.find_element(By.CSS_SELECTOR, '#tree input[data-signal="%s"]' % sid)

    def series(key):
        return next((p["series"] for p in js("return inspector.panels()") if p["key"] == key), [])

    def lines_drawn(key):
        """The legend's entries of a panel: one per line dygraphs draws."""
        return js("""const p = document.querySelector('.panel[data-key="' + arguments[0] + '"]');
                     return p ? p.querySelectorAll('.legend > span').length : 0;""", key)

    # start from nothing shown
    for sid in js("return inspector.shown()"):
        driver.find_element(By.CSS_SELECTOR, '#tree input[data-signal="%s"]' % sid).click()
    check(js("return inspector.panels().length") == 0, "unticking every signal leaves no panel")

    # ---- toggling a signal adds and removes its line ----
    _, vA = box("runA", "sig", "v")
    _, vB = box("runB", "sig", "v")
    vA.click()
    check(series("sig/v") == ["runA"], "ticking runA sig/v draws its line: %s" % series("sig/v"))
    vB.click()
    check(series("sig/v") == ["runA", "runB"] and lines_drawn("sig/v") == 2,
          "ticking runB sig/v overlays it in the same panel: %s" % series("sig/v"))
    driver.save_screenshot(os.path.join(OUT, "inspector_overlay.png"))
    vA.click()
    check(series("sig/v") == ["runB"] and lines_drawn("sig/v") == 1, "unticking runA sig/v removes its line")
    vB.click()
    check(series("sig/v") == [], "unticking the last signal removes the panel")

    # ---- drag-zoom: every panel follows; double-click resets ----
    box("runA", "sig", "x")[1].click()
    box("runB", "sig", "x")[1].click()
    box("runA", "other", "w")[1].click()
    box("runA", "sig", "u")[1].click()
    panels = js("return inspector.panels()")
    check(len(panels) == 3, "three panels: %s" % [p["key"] for p in panels])
    full = [p["xRange"] for p in panels]
    canvas = driver.find_element(By.CSS_SELECTOR, '.panel[data-key="sig/x"] .graph canvas')
    w = canvas.size["width"]
    ActionChains(driver).move_to_element_with_offset(canvas, int(-0.25 * w), 0).click_and_hold() \
        .move_by_offset(int(0.3 * w), 0).move_by_offset(int(0.05 * w), 0).release().perform()
    time.sleep(0.3)
    zoomed = [p["xRange"] for p in js("return inspector.panels()")]
    same = all(abs(z[0] - zoomed[0][0]) < 1e-12 and abs(z[1] - zoomed[0][1]) < 1e-12 for z in zoomed)
    narrower = zoomed[0][1] - zoomed[0][0] < 0.6 * (full[0][1] - full[0][0]) and zoomed[0][0] > full[0][0]
    check(same and narrower, "a drag-zoom gives every panel the same, narrower x-range: %s (full %s)" % (zoomed, full))
    driver.save_screenshot(os.path.join(OUT, "inspector_zoom.png"))
    ActionChains(driver).move_to_element(canvas).double_click().perform()
    time.sleep(0.3)
    reset = [p["xRange"] for p in js("return inspector.panels()")]
    check(reset == full, "a double-click resets every panel: %s" % reset)

    # ---- the cursor readout is the CSV's value at the cursor's time ----
    ActionChains(driver).move_to_element_with_offset(canvas, int(0.1 * w), 0).perform()
    time.sleep(0.2)
    text = driver.find_element(By.ID, "cursor-t").text
    m = re.search(r"t = ([-0-9.e+]+)", text)
    check(m is not None, "moving the mouse over a plot sets the cursor: '%s'" % text)
    if m:
        t = float(m.group(1))
        signals = {s["id"]: s for s in js("return inspector.signals()")}
        readout = js("return inspector.readout()")
        check(len(readout) == 4, "the readout lists every shown signal: %d" % len(readout))
        for row in readout:
            s = signals[row["id"]]
            want = csv_value_at(s["run"], s["scope"], s["name"], t)
            got = float(row["text"])
            # the page keeps values as float32 and shows 7 significant digits
            check(abs(got - want) <= 1e-6 * max(1.0, abs(want)),
                  "readout %s %s/%s at t=%g: %r, the CSV has %r" % (s["run"], s["scope"], s["name"], t, got, want))
    driver.save_screenshot(os.path.join(OUT, "inspector_cursor.png"))

    # ---- compare: exactly the signal beyond the tolerance fails ----
    driver.find_element(By.CSS_SELECTOR, 'nav .tab[data-view="compare"]').click()
    Select(driver.find_element(By.ID, "cmp-a")).select_by_value("runA")
    Select(driver.find_element(By.ID, "cmp-b")).select_by_value("runB")
    for field, value in (("cmp-abs", "1e-6"), ("cmp-rel", "1e-3")):
        e = driver.find_element(By.ID, field)
        e.clear()
        e.send_keys(value)
    driver.find_element(By.ID, "cmp-run").click()
    time.sleep(0.3)
    rows = js("""return [...document.querySelectorAll('#cmp-table tr[data-signal]')].map(r =>
                 [r.dataset.signal, r.className, r.cells[1].textContent]);""")
    failed = sorted(r[0] for r in rows if r[1] == "fail")
    passed = sorted(r[0] for r in rows if r[1] == "pass")
    check(failed == ["sig/v"], "compare fails exactly sig/v: %s" % failed)
    check(passed == ["other/w", "sig/u", "sig/x"], "and passes the others: %s" % passed)
    v_diff = next((float(r[2]) for r in rows if r[0] == "sig/v"), None)
    check(v_diff is not None and abs(v_diff - 0.1) < 1e-6, "max |A - B| of sig/v is 0.1: %s" % v_diff)
    driver.save_screenshot(os.path.join(OUT, "inspector_compare.png"))
    Select(driver.find_element(By.ID, "cmp-b")).select_by_value("runC")
    driver.find_element(By.ID, "cmp-run").click()
    summary = driver.find_element(By.ID, "cmp-summary")
    check("no common signal" in summary.text and summary.get_attribute("class") == "error",
          "two runs with no common signal are said to be: '%s'" % summary.text)

    # ---- no console errors ----
    errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
    check(errors == [], "the browser logged no error: %s" % errors)

    # ---- --serve: the same page over HTTP, the zoomed window at full resolution, nothing outside ----
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    server = subprocess.Popen([BLOCKSIM, "inspect", os.path.join(data, "runA"), os.path.join(data, "runB"),
                               "--serve", "--port", str(port), "--resolution", "50"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline()
        check(line.startswith("serving ") and ("127.0.0.1:%d" % port) in line, "--serve starts: '%s'" % line.strip())

        def status(path):
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
            c.request("GET", path)  # sent as it is: no client-side normalisation
            r = c.getresponse()
            r.read()
            c.close()
            return r.status

        check(status("/files/0/sig.csv") == 200, "a served folder's log can be fetched")
        for attack in ("/files/0/../runB/sig.csv", "/files/0/../../../../etc/passwd", "/files/0/%2e%2e/runB/sig.csv",
                       "/files/0/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd", "/files/0/..%2f..%2fetc%2fpasswd", "/files/0//etc/passwd",
                       "/files/%2fetc%2fpasswd", "/files/2/sig.csv", "/window?src=0/../runB/sig.csv&t0=0&t1=1",
                       "/window?src=%2Fetc%2Fpasswd&t0=0&t1=1", "/window?src=0%2F%2e%2e%2Fsig.csv&t0=0&t1=1"):
            check(status(attack) == 403, "refused: " + attack)
        second = subprocess.run([BLOCKSIM, "inspect", os.path.join(data, "runA"), "--serve", "--port", str(port)],
                                capture_output=True, text=True, timeout=30)
        check(second.returncode == 2 and second.stderr.startswith("127.0.0.1:%d: error: " % port),
              "a port in use is exit 2: %d '%s'" % (second.returncode, second.stderr.strip()))

        driver.get("http://127.0.0.1:%d/" % port)
        for _ in range(100):
            if js("return !!window.inspector"):
                break
            time.sleep(0.05)
        for sid in js("return inspector.shown()"):
            js("inspector.show(arguments[0], false)", sid)
        sid_v = next(s["id"] for s in js("return inspector.signals()") if s["run"] == "runA" and s["name"] == "v")
        js("inspector.show(arguments[0], true)", sid_v)
        before = next(p["points"] for p in js("return inspector.panels()"))
        check(before == 100, "the served page holds the envelope: %d points" % before)
        js("inspector.zoom(1.0, 1.5)")
        for _ in range(100):
            if js("return inspector.windowed().length"):
                break
            time.sleep(0.05)
        windowed = js("return inspector.windowed()")
        want_rows = sum(1 for t in T if 1.0 <= t <= 1.5) + 2
        check(any(w["id"] == sid_v and w["rows"] == want_rows and w["points"] == want_rows for w in windowed),
              "a zoom fetches the window at full resolution: %s (want %d rows)" % (windowed, want_rows))
        js("inspector.setCursor(1.23)")
        got = float(next(r["text"] for r in js("return inspector.readout()") if r["id"] == sid_v))
        want = csv_value_at("runA", "sig", "v", 1.23)
        check(abs(got - want) <= 1e-6 * max(1.0, abs(want)), "the window's cursor reads the CSV: %r, %r" % (got, want))
        driver.save_screenshot(os.path.join(OUT, "inspector_serve.png"))
        errors = [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "ERROR")]
        check(errors == [], "the served page logged no error: %s" % errors)
    finally:
        server.send_signal(signal.SIGTERM)
        try:
            code = server.wait(timeout=10)
        except subprocess.TimeoutExpired:
            server.kill()
            code = None
        check(code == 0, "--serve stops on SIGTERM with exit 0: %s" % code)
finally:
    driver.quit()

print("%d failure(s)" % len(FAILURES))
sys.exit(1 if FAILURES else 0)
