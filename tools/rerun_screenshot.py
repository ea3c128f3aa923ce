"""Screenshot the Rerun web viewer while a flight streams into it.

Starts a flight command that serves its recording with the web viewer and prints the viewer's
address (default ``gtm-adaptive fly --rerun-serve``), opens that address in headless Chromium
(Debian's ``chromium``, driven by Playwright for Python, software rendering), waits for the
viewer to load, and saves two screenshots a few seconds apart, so that the plots can be seen to
move between them.

``--synthetic`` streams a made-up flight (rate doublets, damage at 8 s, tuner windows) through
the same Rerun sink instead of flying, which needs no aircraft.

Usage::

    python tools/rerun_screenshot.py [--synthetic] [--out DIR] [--wait S] [--gap S]
                                     [-- COMMAND ...]

Needs ``/usr/bin/chromium`` (``apt-get install chromium``) and ``pip install playwright``
(no browser download: the system Chromium is used).
"""

from __future__ import annotations

import argparse
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

URL_RE = re.compile(r"(http://127\.0\.0\.1:\d+/\?url=\S+)")
CHROMIUM_FLAGS = [
    "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--no-first-run",
]


def synthetic_serve(web_port: int, grpc_port: int, duration_s: float, speed: float) -> int:
    """Stream a synthetic flight into a served Rerun recording, paced at ``speed`` x real time."""
    import numpy as np

    from gtm_adaptive.flightdata import ADAPTIVE, AIRCRAFT, FCC, TUNER_FIELDS, FlightData
    from gtm_adaptive.viewer import RerunSink

    rate = 120.0
    n = int(duration_s * rate) + 1
    data = FlightData(n)
    t = np.arange(n) / rate
    data.t[:] = t
    ac, fc, ad = (data.arrays[c.topic] for c in (AIRCRAFT, FCC, ADAPTIVE))
    ac[:] = 0.0
    fc[:] = 0.0
    ad[:] = 0.0
    t_damage = 8.0
    hit = t >= t_damage
    for i, a in enumerate("pqr"):
        period = (6.0, 8.0, 10.0)[i]
        cmd = np.deg2rad(5.0 - 2.0 * i) * np.sign(np.sin(2 * math.pi * t / period))
        ref = np.zeros(n)
        act = np.zeros(n)
        for k in range(1, n):
            ref[k] = ref[k - 1] + (cmd[k] - ref[k - 1]) / (0.5 * rate)
            act[k] = act[k - 1] + (ref[k] - act[k - 1]) / (0.15 * rate)
        act += hit * np.deg2rad(2.0) * np.exp(-(t - t_damage).clip(0) / 3.0) * np.sin(3 * t)
        fc[:, FCC.index(f"cmd_{a}_rad_s")] = cmd
        fc[:, FCC.index(f"ref_{a}_rad_s")] = ref
        ac[:, AIRCRAFT.index(f"{a}_rad_s")] = act
        fc[:, FCC.index(f"err_{a}_rad_s")] = ref - act
        fc[:, FCC.index(f"uad_{a}_rad_s2")] = hit * 0.05 * np.sin(2.0 * t + i) * (1 + i)
        ad[:, ADAPTIVE.index(f"gamma_{a}")] = 1.0 + hit * (t - t_damage).clip(0) * 0.2
    for k, f in enumerate(("aileron_left_rad", "aileron_right_rad", "elevator_rad",
                           "rudder_rad")):
        ac[:, AIRCRAFT.index(f)] = np.deg2rad(3.0) * np.sin(0.7 * t + k) + hit * np.deg2rad(4.0)
    ac[:, AIRCRAFT.index("phi_rad")] = np.cumsum(ac[:, AIRCRAFT.index("p_rad_s")]) / rate
    ac[:, AIRCRAFT.index("theta_rad")] = np.deg2rad(3.0) + np.cumsum(
        ac[:, AIRCRAFT.index("q_rad_s")]) / rate
    ac[:, AIRCRAFT.index("psi_rad")] = np.cumsum(ac[:, AIRCRAFT.index("r_rad_s")]) / rate
    ac[:, AIRCRAFT.index("alpha_rad")] = np.deg2rad(3.0) + 0.2 * ac[:, AIRCRAFT.index("theta_rad")]

    sink = RerunSink("serve", web_port=web_port, grpc_port=grpc_port, send_interval_s=0.2)
    print(sink.url, flush=True)
    sink.open(data, scenario_resolved={}, scenario_name="synthetic", scenario_text="# synthetic\n",
              scenario_filename="synthetic.toml", tuned_axes=["p", "q", "r"], target_pm_deg=45.0)
    batch = int(0.25 * rate)
    start_wall = time.perf_counter()
    next_window = 1.0
    for a in range(0, n, batch):
        b = min(n, a + batch)
        if a <= t_damage * rate < b:
            sink.event(t_damage, "damage", {"wing_loss": 0.25})
        while next_window <= t[b - 1]:
            for i, axis in enumerate("pqr"):
                pm = 60.0 - 15.0 * (next_window > t_damage) + 5.0 * math.sin(next_window + i)
                rec = dict(zip(TUNER_FIELDS, (0.3 + 0.1 * i + 0.05 * math.sin(next_window),
                                              1.0, 0.3, pm, 0.2 - 0.02 * i, 2.0)))
                sink.window(axis, next_window, rec)
            next_window += 1.0
        sink.flush(data, a, b)
        lag = t[b - 1] / speed - (time.perf_counter() - start_wall)
        if lag > 0:
            time.sleep(lag)
    sink.close({"status": "completed", "t_end_s": float(t[-1]), "steps": n})
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    while True:  # keep serving until stopped
        time.sleep(1.0)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--synthetic", action="store_true", help="stream a synthetic flight")
    ap.add_argument("--out", default="screenshots", help="folder for the PNGs")
    ap.add_argument("--wait", type=float, default=30.0, help="s to let the viewer load")
    ap.add_argument("--gap", type=float, default=5.0, help="s between the two screenshots")
    ap.add_argument("--web-port", type=int, default=9090)
    ap.add_argument("--grpc-port", type=int, default=9876)
    ap.add_argument("--duration", type=float, default=60.0, help="synthetic flight length, s")
    ap.add_argument("--speed", type=float, default=1.0, help="synthetic flight pace")
    ap.add_argument("--width", type=int, default=1800)
    ap.add_argument("--height", type=int, default=1100)
    ap.add_argument("--serve-synthetic", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("command", nargs="*", help="flight command (default: gtm-adaptive fly "
                    "--rerun-serve)")
    args = ap.parse_args(argv)
    if args.serve_synthetic:
        return synthetic_serve(args.web_port, args.grpc_port, args.duration, args.speed)

    if args.synthetic:
        cmd = [sys.executable, __file__, "--serve-synthetic", "--web-port", str(args.web_port),
               "--grpc-port", str(args.grpc_port), "--duration", str(args.duration),
               "--speed", str(args.speed)]
    else:
        cmd = args.command or ["gtm-adaptive", "fly", "--rerun-serve", "--realtime", "1", "--no-log",
                               "--quiet"]
    chromium = Path("/usr/bin/chromium")
    if not chromium.exists():
        print("needs /usr/bin/chromium (apt-get install chromium)", file=sys.stderr)
        return 2
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        print("needs Playwright for Python (pip install playwright)", file=sys.stderr)
        return 2

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    found: list[str] = []
    ready = threading.Event()

    def pump() -> None:
        for line in proc.stdout:
            sys.stdout.write(f"[flight] {line}")
            m = URL_RE.search(line)
            if m and not found:
                found.append(m.group(1))
                ready.set()
        ready.set()

    threading.Thread(target=pump, daemon=True).start()
    try:
        if not ready.wait(120) or not found:
            print("the flight command printed no viewer address", file=sys.stderr)
            return 1
        url = found[0]
        print(f"opening {url}")
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=str(chromium), headless=True,
                                         args=CHROMIUM_FLAGS)
            page = browser.new_page(viewport={"width": args.width, "height": args.height})
            page.goto(url, wait_until="load", timeout=120_000)
            page.wait_for_timeout(args.wait * 1000)
            shots = []
            for i in (1, 2):
                path = out / f"rerun_{i}.png"
                page.screenshot(path=str(path))
                shots.append(path)
                print(f"saved {path}")
                if i == 1:
                    page.wait_for_timeout(args.gap * 1000)
            browser.close()
    finally:
        if proc.poll() is None:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
    return 0


if __name__ == "__main__":
    sys.exit(main())
