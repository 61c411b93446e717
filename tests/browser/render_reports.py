#!/usr/bin/env python3
# A real browser renders the report of every spec in specs/: Chromium headless takes a screenshot of each, which must
# not be blank (some ink, the triads' red, green and blue, dark text), and the page must log no console message (it
# has no script, so any message is a defect: a resource it could not load, markup it refused).
# Called by CTest: render_reports.py --kingen EXE --specs DIR --work DIR
import argparse
import pathlib
import shutil
import subprocess
import sys
import time

from png import read_png

WINDOW = (1200, 1400)
# The triads' colours (generator/kingen/draw/triad.hpp) and how near a pixel must be to count.
TRIAD_COLOURS = {"red": (214, 39, 40), "green": (44, 160, 44), "blue": (31, 119, 180)}
NEAR = 40
MIN_INK, MIN_TRIAD_PIXELS, MIN_TEXT_PIXELS = 0.01, 20, 200


def statistics(png):
    width, height, rows = read_png(png)
    ink = text = 0
    triads = dict.fromkeys(TRIAD_COLOURS, 0)
    for row in rows:
        for p in row:
            if min(p) >= 250:
                continue
            ink += 1
            if max(p) < 80:
                text += 1
            for name, ref in TRIAD_COLOURS.items():
                if sum((a - b) ** 2 for a, b in zip(p, ref)) < NEAR ** 2:
                    triads[name] += 1
    return width, height, ink / (width * height), text, triads


def render(chromium, kingen, spec, work):
    """The problems with the report of `spec`, and a summary line."""
    name = spec.stem
    html, png = work / f"{name}.html", work / f"{name}.png"
    started = time.monotonic()
    made = subprocess.run([kingen, "report", str(spec), "-o", str(html)], capture_output=True, text=True)
    if made.returncode != 0:
        return [f"kingen report failed: {made.stderr.strip()}"], ""
    shot = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                           "--no-default-browser-check", "--hide-scrollbars", f"--user-data-dir={work / ('profile-' + name)}",
                           "--enable-logging=stderr", "--v=0", f"--window-size={WINDOW[0]},{WINDOW[1]}",
                           f"--screenshot={png}", html.resolve().as_uri()],
                          capture_output=True, text=True, timeout=120)
    problems = []
    if shot.returncode != 0 or not png.exists():
        return [f"chromium failed (exit {shot.returncode}): {shot.stderr.strip()[-2000:]}"], ""
    console = [line for line in shot.stderr.splitlines() if ":CONSOLE" in line]
    problems += [f"console: {line}" for line in console]
    width, height, ink, text, triads = statistics(png)
    if (width, height) != WINDOW:
        problems.append(f"screenshot is {width}x{height}, not {WINDOW[0]}x{WINDOW[1]}")
    if ink < MIN_INK:
        problems.append(f"screenshot is blank: {ink:.2%} of it is not white")
    if text < MIN_TEXT_PIXELS:
        problems.append(f"no text: {text} dark pixels")
    problems += [f"no {colour} triad axis: {n} pixels" for colour, n in triads.items() if n < MIN_TRIAD_PIXELS]
    summary = (f"{name}: {ink:.1%} ink, {text} text pixels, triad pixels "
               f"{'/'.join(str(n) for n in triads.values())} (r/g/b), {len(console)} console messages, "
               f"{time.monotonic() - started:.1f} s")
    return problems, summary


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--kingen", required=True)
    parser.add_argument("--specs", required=True, type=pathlib.Path)
    parser.add_argument("--work", required=True, type=pathlib.Path)
    args = parser.parse_args()
    chromium = shutil.which("chromium")
    if chromium is None:
        print("chromium is not installed: scripts/setup.sh installs it (Debian package chromium)", file=sys.stderr)
        return 1
    shutil.rmtree(args.work, ignore_errors=True)
    args.work.mkdir(parents=True)
    specs = sorted(args.specs.glob("*.yaml"))
    if not specs:
        print(f"no specs in {args.specs}", file=sys.stderr)
        return 1
    failed = False
    for spec in specs:
        problems, summary = render(chromium, args.kingen, spec, args.work)
        if summary:
            print(summary)
        for p in problems:
            print(f"{spec.name}: {p}", file=sys.stderr)
        failed = failed or bool(problems)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
