#!/usr/bin/python3
"""The README's picture of the inspector (docs/img/inspector.png): a study's page in headless Chromium with
link 1's position and torque of the three tuned runs overlaid, zoomed into the first 1.5 s, the cursor at 0.2 s.

usage: scripts/inspector_screenshot.py PAGE.html OUT.png   (PAGE from `blocksim inspect out/paper`)
"""
import os
import sys
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

page, png = sys.argv[1], sys.argv[2]
options = webdriver.ChromeOptions()
for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1400,900", "--hide-scrollbars"):
    options.add_argument(a)
driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
try:
    driver.get("file://" + os.path.abspath(page))
    js = driver.execute_script
    for sid in js("return inspector.shown()"):
        js("inspector.show(arguments[0], false)", sid)
    for s in js("return inspector.signals()"):
        if s["run"].startswith("runs/") and s["run"] != "runs/open_loop" and \
                (s["scope"], s["name"]) in (("joints", "q1"), ("torque", "tau1")):
            js("inspector.show(arguments[0], true)", s["id"])
    js("inspector.zoom(0, 1.5); inspector.setCursor(0.2)")
    time.sleep(0.5)
    driver.save_screenshot(png)
finally:
    driver.quit()
