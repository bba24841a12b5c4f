#!/usr/bin/env python3
"""The web monitor in a real browser: a coordinator (with --http-port) and a worker on
loopback, a job of several frames, and headless Chromium through Selenium watching the page:
the job's progress and state, thumbnails of the written frames, the bucket map of a frame
filling in, the job paused and resumed from the page's buttons, and the API's answers. A job
name of markup shows as text. Exits 77 (skipped) when chromium, chromedriver or selenium is
missing; every wait has a deadline, so it ends by itself."""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request

SKIP = 77


def skip(why):
    print("web_monitor_browser: skipped: " + why)
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
except ImportError:
    skip("python3-selenium is not installed for " + sys.executable + " (deploy/install-deps.sh)")


def wait_for(what, condition, seconds):
    """condition()'s first true value, within `seconds`; fails the test naming `what`."""
    deadline = time.monotonic() + seconds
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError("timed out waiting for " + what)
        time.sleep(0.1)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--coordinator", required=True)
    p.add_argument("--worker", required=True)
    p.add_argument("--ribfarm", required=True)
    p.add_argument("--scene", required=True)
    p.add_argument("--screenshot", help="a PNG of the page mid-job, two frames written (docs/web-monitor.png)")
    p.add_argument("--name", default="<img src=x onerror=\"document.title='pwned'\"> shot & <b>1</b>",
                   help="the job's name (by default markup, which the page must show as text)")
    args = p.parse_args()
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver_bin = shutil.which("chromedriver")
    if not chromium:
        skip("chromium is not installed (deploy/install-deps.sh)")
    if not driver_bin:
        skip("chromedriver is not installed (Debian: chromium-driver; deploy/install-deps.sh)")

    scratch = tempfile.mkdtemp(prefix="ribfarm-web-")
    endpoint = "ipc://" + scratch + "/coordinator.ipc"
    processes = []
    browser = None
    try:
        log_path = os.path.join(scratch, "coordinator.log")
        with open(log_path, "w") as log:
            processes.append(subprocess.Popen(
                [args.coordinator, "--listen", endpoint, "--state", scratch + "/state", "--output-root", scratch,
                 "--http-port", "0"], stdout=log, stderr=subprocess.STDOUT))

        def logged_port():
            m = re.search(r"web monitor on http://127\.0\.0\.1:(\d+)/", open(log_path).read())
            return m and int(m.group(1))
        port = wait_for("the coordinator's web monitor", logged_port, 60)
        base = "http://127.0.0.1:%d" % port

        def api(path, method="GET", body=None):
            request = urllib.request.Request(base + path, method=method, data=body,
                                             headers={"Content-Type": "application/json"})
            with urllib.request.urlopen(request, timeout=30) as answer:
                return json.loads(answer.read())

        with open(os.path.join(scratch, "worker.log"), "w") as log:
            processes.append(subprocess.Popen(
                [args.worker, "--coordinator", endpoint, "--cache", scratch + "/cache", "--threads", "2",
                 "--slots", "1"], stdout=log, stderr=subprocess.STDOUT))
        wait_for("the worker", lambda: api("/api/v1/workers")["workers"], 60)

        options = Options()
        options.binary_location = chromium
        for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1400,1250"):
            options.add_argument(flag)
        browser = webdriver.Chrome(service=Service(driver_bin), options=options)
        browser.set_page_load_timeout(30)
        browser.get(base + "/")

        # The page redraws as events come, so elements are found and used in one script each.
        def js(script):
            return browser.execute_script(script)

        def click(selector):
            return js("const e = document.querySelector('%s'); if (e) e.click(); return !!e;" % selector)
        wait_for("the event stream", lambda: js("return document.getElementById('connection').dataset.state") == "open", 30)

        name = args.name
        submitted = subprocess.run([args.ribfarm, "-c", endpoint, "submit", args.scene, "--out", scratch + "/out",
                                    "--buckets", "4x4", "--name", name], capture_output=True, text=True, timeout=60)
        assert submitted.returncode == 0, submitted.stdout + submitted.stderr
        job = api("/api/v1/jobs")["jobs"][-1]["id"]
        row = '#jobs tr[data-job-id="%d"]' % job

        # The job appears from the event stream (no reload), its name as text, not markup.
        def row_state():
            return js("const r = document.querySelector('%s'); return r && r.dataset.state;" % row)
        wait_for("the job's row", row_state, 30)
        shown = js("return document.querySelector('%s td:nth-child(2)').textContent" % row)
        assert shown == name, shown
        assert not js("return document.querySelectorAll('#jobs img, #job-title *').length"), "a job name became markup"
        assert browser.title != "pwned"

        # A frame being rendered, opened: its bucket map fills in from tile events.
        wait_for("a running frame", lambda: click('#frames .frame[data-state="running"]'), 60)
        wait_for("the bucket map", lambda: js("return document.querySelectorAll('#bucket-map .bucket').length") == 16, 30)

        def thumbnails_shown():
            return js("return [...document.querySelectorAll('#frames img.thumb')].filter(i => i.complete && i.naturalWidth > 0).length")
        wait_for("thumbnails of written frames", lambda: thumbnails_shown() >= (2 if args.screenshot else 1), 120)

        def map_mid_frame():
            states = js("return [...document.querySelectorAll('#bucket-map .bucket')].map(b => b.dataset.state)")
            return "done" in states and any(s != "done" for s in states)

        # A later frame, opened while its buckets come in, for the picture of the page mid-job.
        def open_mid_frame():
            if not map_mid_frame():
                click('#frames .frame[data-state="running"]')
            return map_mid_frame()
        wait_for("a frame's bucket map part done", open_mid_frame, 60)
        if args.screenshot:
            browser.save_screenshot(args.screenshot)
            print("web_monitor_browser: wrote " + args.screenshot)
        progress = js("return document.querySelector('%s .progress').textContent" % row)
        assert re.fullmatch(r"\d+%", progress.strip()), progress

        # Pause from the page: the row says so, the API agrees, and its running tasks end.
        assert click('#job-actions button[data-action="pause"]')
        wait_for("the paused row", lambda: row_state() == "paused", 30)
        assert api("/api/v1/jobs/%d" % job)["state"] == "paused"
        paused = wait_for("the running tasks to finish", lambda: (lambda j: j["tasks"]["running"] == 0 and j)(
            api("/api/v1/jobs/%d" % job)), 60)
        assert paused["state"] == "paused" and paused["tasks"]["done"] < paused["tasks"]["total"], paused

        assert click('#job-actions button[data-action="resume"]')
        wait_for("the job to end", lambda: row_state() == "done", 180)
        final = api("/api/v1/jobs/%d" % job)
        assert final["state"] == "done" and final["frames"]["done"] == final["frames"]["total"] == 6, final
        assert all(f["state"] == "done" and f["files"] for f in final["frames_list"]), final
        wait_for("six thumbnails", lambda: thumbnails_shown() == 6, 60)
        with urllib.request.urlopen(base + "/api/v1/jobs/%d/frames/3/thumbnail" % job, timeout=30) as png:
            assert png.headers["Content-Type"] == "image/png" and png.read(8) == b"\x89PNG\r\n\x1a\n"
        workers = api("/api/v1/workers")["workers"]
        assert len(workers) == 1 and workers[0]["tasks_done"] >= 96, workers
        log = api("/api/v1/jobs/%d/log" % job)
        assert log["id"] == job and isinstance(log["lines"], list), log
        print("web_monitor_browser: job %d: paused at %d of %d tasks, resumed, done; 6 thumbnails"
              % (job, paused["tasks"]["done"], paused["tasks"]["total"]))
    finally:
        if browser:
            browser.quit()
        for process in reversed(processes):
            process.send_signal(signal.SIGTERM)
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        if os.environ.get("RIBFARM_KEEP_SCRATCH"):
            print("web_monitor_browser: scratch kept in " + scratch)
        else:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
