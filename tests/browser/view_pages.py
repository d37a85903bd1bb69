#!/usr/bin/python3
"""Opens graspkit view pages in headless Chromium (Selenium + chromium-driver) and checks them.

    view_pages.py PAGES_DIR [--screenshots DIR]

PAGES_DIR is what tests/integration/view_cli.sh wrote: plan-view.html, spatial-view.html,
run/paper_pentagon-view.html and compare/view.html (the paper grasp, the same with the spatial
keys, its simulated run, a 2 x 2 comparison). For each page:
no JavaScript error (the page's own error list and the browser's console log), the scene objects
the page's test hook counts (window.graspkitView) are the expected ones for the paper grasp, and a
screenshot is not blank (pixel statistics, not a golden image). The run page is moved to its last
frame; in the comparison, cells are clicked and shift-clicked into the two panes.
"""
import argparse
import io
import json
import os
import sys
import tempfile
import time

import numpy as np
from PIL import Image
from selenium import webdriver
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.chrome.service import Service as ChromeService
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

# The paper grasp (configs/paper_pentagon.yaml): 3 contacts, each with a normal, a force and a
# friction sector; the reference hand's 10 link shapes (palm + 3 x knuckle, proximal, distal)
# and 3 fingertips; one object.
PAPER = {"contacts": 3, "forces": 3, "normals": 3, "sectors": 3, "cones": 0, "torsion": 0,
         "tips": 3, "links": 10, "object": 1, "deformation": 3}
failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ("--headless=new", "--no-sandbox", "--use-gl=swiftshader", "--enable-unsafe-swiftshader",
                 "--disable-gpu", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--window-size=1400,1000",
                 f"--user-data-dir={tempfile.mkdtemp(prefix='graspkit-view-')}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    service = ChromeService(executable_path="/usr/bin/chromedriver")
    return webdriver.Chrome(options=options, service=service)


def open_page(driver, path):
    start = time.monotonic()
    driver.get("file://" + os.path.abspath(path))
    WebDriverWait(driver, 30, poll_frequency=0.05).until(lambda d: d.execute_script("return window.graspkitView && window.graspkitView.ready"))
    print(f"      {os.path.basename(path)} ready in {time.monotonic() - start:.1f} s")
    return driver.execute_script("return window.graspkitView")


def console_errors(driver):
    return [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def not_blank(driver, name, shots):
    """The viewport canvases hold a drawing: many colours and no single colour covers them."""
    png = driver.get_screenshot_as_png()
    if shots:
        with open(os.path.join(shots, name + ".png"), "wb") as f:
            f.write(png)
    for k, canvas in enumerate(driver.find_elements(By.CSS_SELECTOR, ".viewport canvas")):
        pixels = np.asarray(Image.open(io.BytesIO(canvas.screenshot_as_png)).convert("RGB")).reshape(-1, 3)
        colours, counts = np.unique(pixels // 8, axis=0, return_counts=True)
        drawn = 1.0 - counts.max() / len(pixels)  # share of pixels not of the commonest colour
        check(pixels.std() > 10 and drawn > 0.05 and len(colours) > 50,
              f"{name}: canvas {k} is drawn (std {pixels.std():.1f}, {100 * drawn:.1f} % not background, "
              f"{len(colours)} colours)")


def counts_match(name, counts, expected):
    got = {k: counts.get(k) for k in expected}
    check(got == expected, f"{name}: scene objects {got}" + ("" if got == expected else f", expected {expected}"))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("pages")
    parser.add_argument("--screenshots", help="also keep the full-page screenshots here")
    args = parser.parse_args()
    if args.screenshots:
        os.makedirs(args.screenshots, exist_ok=True)
    start = time.monotonic()
    driver = browser()
    print(f"      Chromium started in {time.monotonic() - start:.1f} s")
    try:
        hook = open_page(driver, os.path.join(args.pages, "plan-view.html"))
        check(hook["kind"] == "plan" and hook["errors"] == [], f"plan: ready, errors {hook['errors']}")
        counts_match("plan", hook["views"][0], PAPER)
        check(hook["views"][0]["meshes"] >= 20, f"plan: {hook['views'][0]['meshes']} meshes")
        not_blank(driver, "view_plan", args.screenshots)
        check(console_errors(driver) == [], f"plan: console errors {console_errors(driver)}")

        # The paper plan with the spatial keys (view_cli.sh adds them): cones and torsion arcs.
        hook = open_page(driver, os.path.join(args.pages, "spatial-view.html"))
        counts_match("spatial plan", hook["views"][0], dict(PAPER, sectors=0, cones=3, torsion=3))
        check(hook["errors"] == [] and console_errors(driver) == [],
              f"spatial plan: errors {hook['errors']} {console_errors(driver)}")

        hook = open_page(driver, os.path.join(args.pages, "run", "paper_pentagon-view.html"))
        check(hook["kind"] == "run" and hook["errors"] == [], f"run: ready, errors {hook['errors']}")
        counts_match("run", hook["views"][0], PAPER)
        frames = hook["run"]["frames"]
        check(frames > 100 and hook["run"]["plots"] == 3, f"run: {frames} frames, {hook['run']['plots']} plots")
        check(len(driver.find_elements(By.CSS_SELECTOR, "#plots svg path")) >= 9, "run: plot curves drawn")
        driver.execute_script("window.graspkitView.setFrame(arguments[0])", frames - 1)
        driver.find_element(By.ID, "play").click()  # from the last frame: restarts at 0 and plays
        WebDriverWait(driver, 10, poll_frequency=0.05).until(lambda d: d.execute_script("return window.graspkitView.run.frame") > 0)
        # Read and click in one script: the page's animation frames cannot run between the two, so
        # a run that reaches its end while WebDriver round-trips cannot restart playback here.
        label = driver.execute_script(
            "const b = document.getElementById('play');"
            "if (b.textContent === 'pause') b.click();"  # still playing: pause it
            "return b.textContent;")
        check(label == "play", f"run: play/pause button reads '{label}' when paused")
        driver.execute_script("window.graspkitView.setFrame(arguments[0])", frames // 2)
        state = driver.execute_script("return window.graspkitView")
        check(state["run"]["frame"] == frames // 2 and state["errors"] == [],
              f"run: slider/play/pause moved the frames, errors {state['errors']}")
        not_blank(driver, "view_run", args.screenshots)
        check(console_errors(driver) == [], f"run: console errors {console_errors(driver)}")

        hook = open_page(driver, os.path.join(args.pages, "compare", "view.html"))
        compare = hook["compare"]
        check(hook["errors"] == [] and compare["problems"] == 2 and compare["variants"] == 2 and
              compare["cells"] == 4 and compare["plans"] == 4,
              f"compare: {compare['problems']} problems x {compare['variants']} variants, "
              f"{compare['plans']} plans, errors {hook['errors']}")
        check(compare["a"] == 0 and compare["b"] == 1, f"compare: panes start at cells {compare['a']}, {compare['b']}")
        counts_match("compare pane A (paper, eq15)", hook["views"][0], PAPER)
        cells = driver.find_elements(By.CSS_SELECTOR, "#compare-table td.cell")
        cells[2].click()  # the generated problem, first variant: no hand, fingertips at the targets
        ActionChains(driver).key_down(Keys.SHIFT).click(cells[3]).key_up(Keys.SHIFT).perform()
        state = driver.execute_script("return window.graspkitView")
        check(state["compare"]["a"] == int(cells[2].get_attribute("data-cell")) and
              state["compare"]["b"] == int(cells[3].get_attribute("data-cell")),
              f"compare: click and shift-click chose cells {state['compare']['a']}, {state['compare']['b']}")
        counts_match("compare pane A (generated problem)", state["views"][0],
                     {"contacts": 3, "forces": 3, "sectors": 3, "tips": 3, "links": 0, "object": 1})
        check(state["errors"] == [], f"compare: errors {state['errors']}")
        not_blank(driver, "view_compare", args.screenshots)
        check(console_errors(driver) == [], f"compare: console errors {console_errors(driver)}")
    finally:
        driver.quit()
    if failures:
        print(f"view_pages: {len(failures)} checks failed", file=sys.stderr)
        return 1
    print("view_pages: plan, run and compare pages ok in Chromium")
    return 0


if __name__ == "__main__":
    sys.exit(main())
