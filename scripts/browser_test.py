#!/usr/bin/env python3
"""The phase-diagram page in headless Chromium, by WebDriver (Debian's python3-selenium).

Usage: browser_test.py RESULTS_DIR... [--screenshot PNG] [--rates DIR [--rates-screenshot PNG]]
                       [--facets DIR [--facets-screenshot PNG]] [--large DIR]

Each RESULTS_DIR is a sweep's results folder on which `vesphase plot` has run
(phase-diagram.html, points/<key>/trajectory.svg); its page is opened from the file system.
The screenshot is of the last folder's page. Checks: every point of
summary.csv has a marker; hovering two chosen points and focusing a third shows their numbers
as summary.csv and summary.json have them; clicking shows that point's figure (loaded); the
filters hide what they should; the boundary from boundary.csv (when the folder has one) is
drawn; the browser logged no error. With --rates, DIR is a sweep folder holding only its
summary.csv, boundary.csv and spec.json (the committed paper sweep): every point has a marker, and one point of
each migration label shows its drift rate, corrected standard error, significance and rate
threshold as summary.csv has them. With --facets, DIR is a sweep with facet axes after `vesphase
plot`: its selector lists every facet under facets/, shows the first facet's page in its frame
with one marker per row of that facet's summary.csv, and switching the selector shows the next
facet's page and points. With --large, DIR is a dense sweep (10,000 points): its page loads,
has a marker per row, hovers the points it is asked to and filters (timed). Prints
`browser test: N passed, M failed`; exit 1 on any failure.
"""

import csv
import json
import os
import re
import sys
import tempfile
import time
import traceback

from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select, WebDriverWait

argv = sys.argv[1:]


def option(name):
    """The absolute path after `name` in argv (removed from it), or None."""
    if name not in argv:
        return None
    i = argv.index(name)
    value = os.path.abspath(argv[i + 1])
    del argv[i : i + 2]
    return value


SHOT = option("--screenshot")
FACETS_SHOT = option("--facets-screenshot")
FACETS = option("--facets")
RATES_SHOT = option("--rates-screenshot")
RATES = option("--rates")
LARGE = option("--large")
FOLDERS = [os.path.abspath(a) for a in argv]
assert FOLDERS, __doc__
ROOT = PAGE = None
ROWS, KEYS = [], []


def use_folder(root):
    global ROOT, PAGE, ROWS, KEYS
    ROOT = root
    PAGE = "file://" + os.path.join(ROOT, "phase-diagram.html")
    with open(os.path.join(ROOT, "summary.csv"), newline="") as f:
        ROWS = list(csv.DictReader(f))
    KEYS = [r["key"] for r in ROWS]


def summary_json(key):
    with open(os.path.join(ROOT, "points", key, "summary.json")) as f:
        return json.load(f)


passed, failed = 0, 0


def check(name, fn):
    global passed, failed
    try:
        fn()
        passed += 1
        print(f"ok   {os.path.basename(ROOT)}: {name}")
    except Exception as e:  # noqa: BLE001 - every failure is reported, then counted
        failed += 1
        print(f"FAIL {os.path.basename(ROOT)}: {name}: {type(e).__name__}: {e}")
        traceback.print_exc(limit=2)


def close(a, b, rel=1e-3):
    assert abs(a - b) <= rel * max(abs(a), abs(b), 1e-300), f"{a} != {b}"


def numbers(text):
    return [float(x.replace("\u2212", "-")) for x in re.findall(r"[-\u2212]?\d+(?:\.\d+)?(?:e[-+]?\d+)?", text)]


profile = tempfile.mkdtemp(prefix="vesphase-chromium-")
opts = Options()
opts.binary_location = os.environ.get("CHROMIUM", "/usr/bin/chromium")
for flag in [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-dev-shm-usage", f"--user-data-dir={profile}", "--window-size=1800,1250",
    "--allow-file-access-from-files",
]:
    opts.add_argument(flag)
opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
driver = webdriver.Chrome(
    service=Service(os.environ.get("CHROMEDRIVER", "/usr/bin/chromedriver")), options=opts
)
driver.set_page_load_timeout(30)
wait = WebDriverWait(driver, 10)


def load():
    driver.get(PAGE)
    wait.until(lambda d: d.execute_script("return window.vesphasePageReady === true"))


def marker(key):
    return driver.find_element(By.CSS_SELECTOR, f'#points .pt[data-key="{key}"]')


def visible_keys():
    return sorted(
        g.get_attribute("data-key")
        for g in driver.find_elements(By.CSS_SELECTOR, "#points .pt")
        if g.is_displayed()
    )


def tip_field(field):
    return driver.find_element(By.CSS_SELECTOR, f'#tip dd[data-field="{field}"]').text


def park_mouse():
    ActionChains(driver).move_to_element_with_offset(
        driver.find_element(By.TAG_NAME, "h1"), 0, 0
    ).perform()


def run_folder(shot):
    load()

    def every_point_present():
        assert driver.title.startswith(json.load(open(os.path.join(ROOT, "spec.json")))["name"])
        got = [g.get_attribute("data-key") for g in driver.find_elements(By.CSS_SELECTOR, "#points .pt")]
        assert sorted(got) == sorted(KEYS), f"markers {got} vs summary.csv {KEYS}"
        assert all(marker(k).is_displayed() for k in KEYS)
        rows = driver.find_elements(By.CSS_SELECTOR, "#point-list tbody tr")
        assert [r.get_attribute("data-key") for r in rows] == KEYS
        assert driver.find_element(By.ID, "shown").text == f"{len(KEYS)} of {len(KEYS)} points shown"
        # The SVG's own markers were replaced, not doubled: no element in the marker inks.
        inks = driver.execute_script(
            "return document.querySelectorAll('#map-svg [fill=\"#101011\"], #map-svg [stroke=\"#101013\"], "
            "#map-svg [stroke=\"#D7191C\"], #map-svg [fill=\"#101012\"]').length")
        assert inks == 0, inks

    check("every point of summary.csv has one marker and one list row", every_point_present)

    def hover_shows(row, via_focus=False):
        key = row["key"]
        g = marker(key)
        if via_focus:
            park_mouse()
            driver.execute_script("arguments[0].focus()", g)
        else:
            ActionChains(driver).move_to_element(g).perform()
        wait.until(lambda d: d.find_element(By.ID, "tip").is_displayed())
        tip = driver.find_element(By.ID, "tip")
        assert tip.get_attribute("data-i") == str(KEYS.index(key))
        close(numbers(tip_field("capillary"))[0], float(row["capillary"]))
        close(numbers(tip_field("viscosity_ratio"))[0], float(row["viscosity_ratio"]))
        assert tip_field("migration") == row["migration"].replace("_", "-")
        assert tip_field("dynamics") == row["dynamics"].replace("_", "-")
        if row["drift_rate"]:
            # The rate and its corrected standard error and significance, as summary.csv has them.
            close(numbers(tip_field("drift_rate"))[0], float(row["drift_rate"]))
            if row["drift_rate_stderr"]:
                close(numbers(tip_field("drift_rate_stderr"))[0], float(row["drift_rate_stderr"]))
            if row.get("drift_sigmas"):
                close(numbers(tip_field("drift_sigmas"))[0], float(row["drift_sigmas"]))
                assert tip_field("drift_sigmas").endswith("σ"), tip_field("drift_sigmas")
            if row.get("rate_threshold"):
                close(numbers(tip_field("rate_threshold"))[0], float(row["rate_threshold"]))
        if row["tumbling_period"]:
            close(numbers(tip_field("tumbling_period"))[0], float(row["tumbling_period"]))
        if row["mean_inclination_deg"]:
            close(numbers(tip_field("inclination"))[0], float(row["mean_inclination_deg"]))
        assert tip_field("status").startswith(row["status"]), tip_field("status")
        s = summary_json(key)
        if s.get("reason"):
            assert tip_field("reason") == s["reason"], (tip_field("reason"), s["reason"])
        n = int(row["points"]) if row.get("points") else s["scene"]["resolution"]["points"]
        assert tip_field("resolution") == f"N = {n} nodes", tip_field("resolution")
        close(numbers(tip_field("time"))[0], float(row["final_time"]))
        assert tip_field("key") == key
        assert tip_field("folder") == f"points/{key}/"

    # Two chosen points: one with a drift and a tumbling period, one stopped early with its reason.
    tumbling = next(r for r in ROWS if r["tumbling_period"] and r["status"] != "failed")
    stopped = next(r for r in ROWS if r["status"] == "stopped" and r["drift_rate"])
    failed_row = next(r for r in ROWS if r["status"] == "failed")
    check(f"hover on {tumbling['key']} shows its numbers", lambda: hover_shows(tumbling))
    check(f"hover on {stopped['key']} shows its numbers", lambda: hover_shows(stopped))
    check(f"keyboard focus on {failed_row['key']} shows its numbers",
          lambda: hover_shows(failed_row, via_focus=True))

    def tip_goes():
        park_mouse()
        driver.execute_script("document.activeElement && document.activeElement.blur()")
        wait.until(lambda d: not d.find_element(By.ID, "tip").is_displayed())

    check("the tooltip goes when the pointer and focus leave", tip_goes)

    def click_shows_figure(row, keyboard=False):
        key = row["key"]
        if keyboard:
            driver.execute_script("arguments[0].focus()", marker(key))
            ActionChains(driver).send_keys(Keys.ENTER).perform()
        else:
            ActionChains(driver).move_to_element(marker(key)).click().perform()
        wait.until(lambda d: d.find_element(By.ID, "detail").get_attribute("data-key") == key)
        img = driver.find_element(By.CSS_SELECTOR, "#detail img#figure")
        assert img.get_attribute("src").endswith(f"points/{key}/trajectory.svg"), img.get_attribute("src")
        wait.until(lambda d: d.execute_script(
            "var i = document.getElementById('figure'); return i.complete && i.naturalWidth > 0"))
        assert img.is_displayed()
        assert "selected" in marker(key).get_attribute("class")
        d = driver.find_element(By.CSS_SELECTOR, '#detail dd[data-field="key"]').text
        assert d == key
        assert os.path.exists(os.path.join(ROOT, "points", key, "trajectory.svg"))

    check(f"Enter on {stopped['key']} shows its figure", lambda: click_shows_figure(stopped, keyboard=True))
    check(f"click on {tumbling['key']} shows its figure", lambda: click_shows_figure(tumbling))

    def filters():
        fm = Select(driver.find_element(By.ID, "f-migration"))
        fd = Select(driver.find_element(By.ID, "f-dynamics"))
        hide = driver.find_element(By.ID, "f-hide-failed")
        fm.select_by_value("inward")
        want = sorted(r["key"] for r in ROWS if r["migration"] == "inward")
        assert want and visible_keys() == want, (visible_keys(), want)
        rows = [r.get_attribute("data-key") for r in driver.find_elements(By.CSS_SELECTOR, "#point-list tbody tr") if r.is_displayed()]
        assert sorted(rows) == want
        fm.select_by_value("")
        fd.select_by_value("tumbling")
        want = sorted(r["key"] for r in ROWS if r["dynamics"] == "tumbling")
        assert want and visible_keys() == want, (visible_keys(), want)
        fd.select_by_value("")
        hide.click()
        want = sorted(r["key"] for r in ROWS if r["status"] != "failed")
        assert len(want) < len(ROWS) and visible_keys() == want, (visible_keys(), want)
        assert driver.find_element(By.ID, "shown").text == f"{len(want)} of {len(ROWS)} points shown"
        hide.click()
        assert visible_keys() == sorted(KEYS)

    check("filters show one label only and hide failed points", filters)

    def boundary():
        path = os.path.join(ROOT, "boundary.csv")
        brackets = []
        if os.path.exists(path):
            with open(path, newline="") as f:
                brackets = list(csv.DictReader(f))
        lines = driver.find_elements(By.CSS_SELECTOR, "#boundary g.bracket line")
        assert len(lines) == len(brackets), (len(lines), len(brackets))
        # Laid out or not: a vertical SVG line has a zero-width box, which is_displayed() calls
        # hidden, and checkVisibility() ignores a display: none on an SVG group.
        shown = lambda: [driver.execute_script(
            "var r = arguments[0].getBoundingClientRect(); return r.width + r.height > 0", l) for l in lines]
        if brackets:
            assert all(shown()), shown()
            # Each bracket's ends sit on the markers of its two points, where they exist.
            place = {}
            for r in ROWS:
                t = marker(r["key"]).get_attribute("transform")
                x, y = map(float, re.findall(r"[-\d.]+", t))
                place[(float(r["capillary"]), float(r["viscosity_ratio"]))] = (x, y)
            met = 0
            for b, l in zip(brackets, lines):
                fixed, lo, hi = float(b["fixed_value"]), float(b["low"]), float(b["high"])
                ends = [(fixed, lo), (fixed, hi)] if b["axis"] == "viscosity_ratio" else [(lo, fixed), (hi, fixed)]
                xy = [float(l.get_attribute(a)) for a in ("x1", "y1", "x2", "y2")]
                for (ca, lam), (px, py) in zip(ends, [(xy[0], xy[1]), (xy[2], xy[3])]):
                    if (ca, lam) in place:
                        mx, my = place[(ca, lam)]
                        # (3 px aside, so migration and dynamics brackets on one line both show)
                        assert abs(mx - px) <= 4.0 and abs(my - py) <= 4.0, (b, (mx, my), (px, py))
                        met += 1
            assert met >= 2, met
            driver.find_element(By.ID, "f-boundary").click()
            assert not any(shown()), shown()
            driver.find_element(By.ID, "f-boundary").click()
        else:
            assert driver.find_element(By.ID, "no-boundary").is_displayed()

    check("the regime boundary is drawn as boundary.csv says", boundary)

    def no_console_errors():
        bad = [e for e in driver.get_log("browser") if e.get("level") in ("SEVERE", "ERROR")]
        assert not bad, bad

    check("no errors in the browser log", no_console_errors)

    if shot:
        def screenshot():
            park_mouse()
            click_shows_figure(tumbling)
            # The tooltip of another point as well (the one at the largest Ca, its tooltip
            # opens to the left), so the picture shows both.
            far = max(ROWS, key=lambda r: (float(r["capillary"]), -float(r["viscosity_ratio"])))
            ActionChains(driver).move_to_element(marker(far["key"])).perform()
            wait.until(lambda d: d.find_element(By.ID, "tip").is_displayed())
            h = driver.execute_script("return Math.max(document.querySelector('main').getBoundingClientRect().bottom + 20, 900)")
            driver.set_window_size(1800, int(h) + 140)
            ActionChains(driver).move_to_element(marker(far["key"])).perform()
            time.sleep(0.3)
            driver.save_screenshot(shot)
            assert os.path.getsize(shot) > 10000

        check(f"screenshot {shot}", screenshot)


def rates_folder(shot):
    load()

    def every_point_present():
        got = sorted(g.get_attribute("data-key") for g in driver.find_elements(By.CSS_SELECTOR, "#points .pt"))
        assert got == sorted(KEYS), f"{len(got)} markers vs {len(KEYS)} rows"

    check("every point of summary.csv has one marker", every_point_present)

    def shows_rate(row):
        park_mouse()
        ActionChains(driver).move_to_element(marker(row["key"])).perform()
        wait.until(lambda d: d.find_element(By.ID, "tip").get_attribute("data-i") == str(KEYS.index(row["key"])))
        assert tip_field("migration") == row["migration"].replace("_", "-")
        for col in ["drift_rate", "drift_rate_stderr", "drift_sigmas", "rate_threshold"]:
            if row[col]:  # empty where the standard error could not be estimated
                close(numbers(tip_field(col))[0], float(row[col]))
        if row["migration"] == "none" and row["drift_bound"]:
            close(numbers(tip_field("drift_bound"))[0], float(row["drift_bound"]))

    def topmost(row):
        # On a refined map neighbours' markers overlap: hover a point no other marker covers.
        return driver.execute_script(
            "var r = arguments[0].getBoundingClientRect();"
            "var e = document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2);"
            "var g = e && e.closest('.pt'); return g ? g.getAttribute('data-key') : null;",
            marker(row["key"])) == row["key"]

    for label in ["inward", "outward", "none"]:
        row = next((r for r in ROWS if r["migration"] == label and r["drift_rate"] and topmost(r)), None)
        if row:
            check(f"{label} point {row['key']} shows its rate, σ and significance",
                  lambda row=row: shows_rate(row))

    if shot:
        def screenshot():
            far = max(ROWS, key=lambda r: (float(r["capillary"]), float(r["viscosity_ratio"])))
            driver.set_window_size(1800, 1250)
            ActionChains(driver).move_to_element(marker(far["key"])).perform()
            wait.until(lambda d: d.find_element(By.ID, "tip").is_displayed())
            time.sleep(0.3)
            driver.save_screenshot(shot)
            assert os.path.getsize(shot) > 10000

        check(f"screenshot {shot}", screenshot)


def facets_folder(root, shot):
    global ROOT
    ROOT = root
    labels = sorted(os.listdir(os.path.join(root, "facets")))

    def facet_keys(label):
        with open(os.path.join(root, "facets", label, "summary.csv"), newline="") as f:
            return sorted(r["key"] for r in csv.DictReader(f))

    def framed_keys():
        driver.switch_to.default_content()
        driver.switch_to.frame(driver.find_element(By.ID, "facet-page"))
        wait.until(lambda d: d.execute_script("return window.vesphasePageReady === true"))
        keys = sorted(g.get_attribute("data-key") for g in driver.find_elements(By.CSS_SELECTOR, "#points .pt"))
        driver.switch_to.default_content()
        return keys

    def selector_lists_every_facet():
        driver.get("file://" + os.path.join(root, "phase-diagram.html"))
        got = sorted(o.get_attribute("value") for o in driver.find_elements(By.CSS_SELECTOR, "#facet option"))
        assert got == labels, f"{got} vs {labels}"

    def first_facet_framed():
        sel = Select(driver.find_element(By.ID, "facet"))
        first = sel.first_selected_option.get_attribute("value")
        keys = framed_keys()
        assert keys == facet_keys(first), f"{len(keys)} markers vs {len(facet_keys(first))} rows of {first}"

    def switching_shows_the_next():
        sel = Select(driver.find_element(By.ID, "facet"))
        other = sel.options[-1].get_attribute("value")
        sel.select_by_value(other)
        wait.until(lambda d: other in d.find_element(By.ID, "facet-page").get_attribute("src").replace("%3D", "=").replace("%2C", ","))
        time.sleep(0.3)
        keys = framed_keys()
        assert keys == facet_keys(other), f"{len(keys)} markers vs {len(facet_keys(other))} rows of {other}"
        assert driver.execute_script("return decodeURIComponent(location.hash)") == "#" + other

    check("the selector lists every facet", selector_lists_every_facet)
    check("the first facet's page is framed with its points", first_facet_framed)
    check("switching the selector shows the next facet's points", switching_shows_the_next)
    if shot:
        def screenshot():
            driver.set_window_size(1800, 1250)
            time.sleep(0.3)
            driver.save_screenshot(shot)
            assert os.path.getsize(shot) > 10000

        check(f"screenshot {shot}", screenshot)


def large_folder(root):
    """A dense map (thousands of points): the page loads, every point has a marker, hovering
    points across the map shows each one's own numbers (no neighbour's target covers it), and
    a filter leaves the expected count; each step's time is printed."""
    use_folder(root)
    t = time.time()
    driver.set_page_load_timeout(120)
    driver.get(PAGE)
    WebDriverWait(driver, 120).until(lambda d: d.execute_script("return window.vesphasePageReady === true"))
    print(f"     large map: {len(ROWS)} points, page ready in {time.time() - t:.1f} s")

    def every_point_present():
        n = driver.execute_script("return document.querySelectorAll('#points .pt').length")
        assert n == len(ROWS), f"{n} markers vs {len(ROWS)} rows"

    check(f"{len(ROWS)} points: one marker each", every_point_present)

    def hovers(row):
        t = time.time()
        park_mouse()
        ActionChains(driver).move_to_element(marker(row["key"])).perform()
        WebDriverWait(driver, 30).until(
            lambda d: d.find_element(By.ID, "tip").get_attribute("data-i") == str(KEYS.index(row["key"])))
        assert tip_field("migration") == row["migration"].replace("_", "-")
        print(f"     hover {row['key']}: {time.time() - t:.2f} s")

    for row in [ROWS[0], ROWS[len(ROWS) // 2 + 7], ROWS[-1]]:
        check(f"hovering point {row['key']} shows its own numbers", lambda row=row: hovers(row))

    def filter_counts():
        t = time.time()
        Select(driver.find_element(By.ID, "f-migration")).select_by_value("inward")
        want = sum(r["migration"] == "inward" for r in ROWS)
        assert 0 < want < len(ROWS)
        WebDriverWait(driver, 30).until(
            lambda d: d.find_element(By.ID, "shown").text == f"{want} of {len(ROWS)} points shown")
        print(f"     filter: {time.time() - t:.2f} s")
        Select(driver.find_element(By.ID, "f-migration")).select_by_value("")

    check("the migration filter leaves the inward points", filter_counts)


try:
    if LARGE:
        large_folder(LARGE)
    if FACETS:
        facets_folder(FACETS, FACETS_SHOT)
    for n, folder in enumerate(FOLDERS):
        use_folder(folder)
        run_folder(SHOT if n == len(FOLDERS) - 1 else None)
    if RATES:
        use_folder(RATES)
        rates_folder(RATES_SHOT)
finally:
    driver.quit()

print(f"browser test: {passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
