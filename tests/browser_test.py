#!/usr/bin/python3
"""The tool's pictures in a real browser.

    browser_test.py ARGES WORKDIR

Builds a small collection of generated creatures, indexes it, and writes the pages of
`arges query --html` and `arges eval --html` and the picture of `arges match --svg`. Each is
opened in headless Chromium over the DevTools protocol: the page must load without a script
error or an error in the console, and in its screenshot every picture's cell must be drawn
(at least 5% of its pixels away from the background), and there must be as many pictures as
the page has objects. The screenshots are left in WORKDIR (page-query.png, ...).

Exits 77 (a skip for ctest) when no Chromium is installed (scripts/setup installs Debian's),
or when the Python module `websocket` (python3-websocket) is missing.
"""
import base64
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request
import zlib

SKIP = 77


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def decode_png(data):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("the screenshot is not a PNG")
    at, idat, width, height, channels = 8, b"", 0, 0, 0
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        at += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour not in (2, 6):
                fail(f"unexpected PNG format (depth {depth}, colour type {colour})")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        previous = line
    return width, height, channels, rows


class Browser:
    """Headless Chromium driven over the DevTools protocol (one page)."""

    def __init__(self, chromium, profile):
        import websocket  # python3-websocket
        self.process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
             "--remote-debugging-port=0", "--user-data-dir=" + profile, "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(profile, "DevToolsActivePort")
        for _ in range(300):
            if os.path.exists(port_file) and open(port_file).read().count("\n") >= 1:
                break
            time.sleep(0.1)
        else:
            self.close()
            fail("Chromium did not start (no DevToolsActivePort)")
        port = open(port_file).read().split("\n")[0]
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list"))
        page = next(t for t in targets if t["type"] == "page")
        self.socket = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=60)
        self.next_id = 0
        self.events = []
        for domain in ("Page", "Runtime", "Log"):
            self.call(domain + ".enable")

    def call(self, method, **params):
        self.next_id += 1
        self.socket.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.socket.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    fail(f"{method}: {message['error']}")
                return message.get("result", {})
            self.events.append(message)

    def wait_for(self, event, seconds=60):
        deadline = time.time() + seconds
        while time.time() < deadline:
            if any(e.get("method") == event for e in self.events):
                return
            self.events.append(json.loads(self.socket.recv()))
        fail("no " + event)

    def errors(self):
        out = []
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                out.append("exception: " + json.dumps(p.get("exceptionDetails", {}))[:300])
            elif m == "Runtime.consoleAPICalled" and p.get("type") == "error":
                out.append("console.error: " + json.dumps(p.get("args", []))[:300])
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("log: " + p["entry"].get("text", "")[:300])
        return out

    def open(self, path, width=1300):
        self.events = []
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=800,
                  deviceScaleFactor=1, mobile=False)
        self.call("Page.navigate", url="file://" + os.path.abspath(path))
        self.wait_for("Page.loadEventFired")

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in r:
            fail("evaluate: " + json.dumps(r["exceptionDetails"])[:300])
        return r["result"]["value"]

    def screenshot(self, width, height):
        self.call("Emulation.setDeviceMetricsOverride", width=width, height=height,
                  deviceScaleFactor=1, mobile=False)
        shot = self.call("Page.captureScreenshot", format="png", captureBeyondViewport=True)
        return base64.b64decode(shot["data"])

    def close(self):
        try:
            self.socket.close()
        except Exception:
            pass
        self.process.terminate()
        self.process.wait(timeout=30)


# The boxes of the page's pictures (document coordinates) and whether each holds a picture.
BOXES = """JSON.stringify({
  width: document.documentElement.scrollWidth, height: document.documentElement.scrollHeight,
  boxes: [...document.querySelectorAll(SELECTOR)].map(e => {
    const r = e.getBoundingClientRect();
    return [r.left + scrollX, r.top + scrollY, r.width, r.height,
            e.querySelector('svg') || e.tagName == 'svg' ? 1 : 0];
  })})"""


def check_page(browser, path, selector, pictures, shot_path):
    """Opens `path`, checks it loaded cleanly and that the `pictures` elements matching
    `selector` are all drawn in its screenshot, saved to `shot_path`."""
    browser.open(path)
    layout = json.loads(browser.evaluate(BOXES.replace("SELECTOR", json.dumps(selector))))
    errors = browser.errors()
    if errors:
        fail(f"{path}: errors while loading: " + "; ".join(errors))
    boxes = layout["boxes"]
    drawn = [b for b in boxes if b[4]]
    if len(drawn) != pictures:
        fail(f"{path}: {len(drawn)} pictures of {len(boxes)} cells, expected {pictures}")
    png = browser.screenshot(int(layout["width"]), int(layout["height"]))
    with open(shot_path, "wb") as f:
        f.write(png)
    width, height, channels, rows = decode_png(png)
    backgrounds = {(250, 250, 250), (255, 255, 255)}
    for i, (x, y, w, h, _) in enumerate(drawn):
        x0, y0 = max(0, int(x)), max(0, int(y))
        x1, y1 = min(width, int(x + w)), min(height, int(y + h))
        if x1 <= x0 or y1 <= y0:
            fail(f"{path}: picture {i} lies outside the screenshot ({x}, {y}, {w}, {h})")
        total = inked = 0
        for yy in range(y0, y1, 2):
            row = rows[yy]
            for xx in range(x0, x1, 2):
                total += 1
                if tuple(row[xx * channels:xx * channels + 3]) not in backgrounds:
                    inked += 1
        if inked < 0.05 * total:
            fail(f"{path}: picture {i} at ({x0}, {y0}) is not drawn "
                 f"({inked} of {total} sampled pixels off the background)")
    print(f"{path}: loaded without errors, {pictures} pictures drawn; screenshot {shot_path}")


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    arges, work = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: no Chromium installed (scripts/setup installs Debian's chromium)")
        return SKIP
    try:
        import websocket  # noqa: F401
    except ImportError:
        print("SKIP: no Python module websocket (Debian's python3-websocket)")
        return SKIP
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    def run(*args):
        r = subprocess.run([arges, *args], cwd=work, capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"arges {' '.join(args)}: exit {r.returncode}: {r.stderr}")
        return r

    lines = ["path\tclass"]
    for limbs, seeds in ((3, (1, 2, 3)), (5, (1, 2, 3))):
        for seed in seeds:
            name = f"c{limbs}_{seed}.off"
            run("creature", name, "--limbs", str(limbs), "--seed", str(seed), "--jitter", "0.02",
                "--bend", str(0.4 * (seed - 1)))
            lines.append(f"{name}\tlimbs{limbs}")
    with open(os.path.join(work, "labels.tsv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    run("index", "labels.tsv", "-o", "db.arges")
    run("query", "db.arges", "c5_1.off", "-k", "4", "--html", "query.html")
    run("eval", "db.arges", "--html", "eval.html")
    run("match", "c5_1.off", "c3_2.off", "--svg", "match.svg")

    profile = tempfile.mkdtemp(prefix="arges-chromium-")
    browser = Browser(chromium, profile)
    try:
        check_page(browser, os.path.join(work, "query.html"), ".pic", 5,
                   os.path.join(work, "page-query.png"))
        # Two classes: the worst query of each with its first three answers.
        check_page(browser, os.path.join(work, "eval.html"), ".pic", 8,
                   os.path.join(work, "page-eval.png"))
        check_page(browser, os.path.join(work, "match.svg"), "svg", 1,
                   os.path.join(work, "match.png"))
    finally:
        browser.close()
        shutil.rmtree(profile, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
