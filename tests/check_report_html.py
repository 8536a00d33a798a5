#!/usr/bin/env python3
"""report.html in a real browser: headless Chromium (Debian's chromium) opens the page from
disk and this script drives it over the DevTools protocol (Debian's python3-websocket):

  check_report_html.py dom REPORT.html RESULTS.json [REPORT.html RESULTS.json ...]
  check_report_html.py screenshot REPORT.html [SAVE.png]

dom: after the page's scripts ran, the ranked table has one row per candidate of results.json
(and the baseline's row when there is one), there is a canvas with a drawn chart per plot of
the page's JSON block (the content of plot-data.json when the run wrote it too), a click on a
header orders the rows by that column (checked against the order computed here from the page's
own cells), hovering the Pareto front's first point shows its parameters and metrics, a click
on it (or, with no front drawn, on a row of the ranked table) selects that design, and the text
filter hides the rows it does not match. A page of a run with nothing feasible must say so.
screenshot: a 1280x800 screenshot of the charts is not blank (many colours, not all white);
SAVE.png keeps it.
Either fails on any console error, uncaught exception or network request (anything but the
file itself). Exits 77 (ctest's SKIP) when chromium is not installed."""
import base64
import html.parser
import io
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

SKIP = 77


def fail(message):
    print(f"check_report_html: {message}", file=sys.stderr)
    sys.exit(1)


class Browser:
    """One headless Chromium with one page, driven over the DevTools protocol."""

    def __init__(self, chromium):
        import websocket  # python3-websocket

        self.profile = tempfile.mkdtemp(prefix="drivesweep-chromium-")
        args = [chromium, "--headless", "--disable-gpu", "--no-first-run",
                "--no-default-browser-check", "--disable-extensions",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--remote-debugging-port=0",
                f"--user-data-dir={self.profile}", "--window-size=1280,800", "about:blank"]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")  # Chromium's sandbox refuses to run as root
        self.process = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = pathlib.Path(self.profile, "DevToolsActivePort")
        deadline = time.time() + 30
        while not port_file.exists() or not port_file.read_text().strip():
            if time.time() > deadline or self.process.poll() is not None:
                self.close()
                fail("chromium did not start its DevTools endpoint within 30 s")
            time.sleep(0.05)
        port = port_file.read_text().split()[0]
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list") as r:
            page = next(t for t in json.load(r) if t["type"] == "page")
        self.socket = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=30,
                                                  suppress_origin=True)
        self.next_id = 0
        self.events = []
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(f"{domain}.enable")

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

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True,
                           awaitPromise=True)
        if "exceptionDetails" in result:
            fail(f"evaluating {expression[:60]}...: {result['exceptionDetails']}")
        return result["result"].get("value")

    def open(self, url):
        self.call("Page.navigate", url=url)
        deadline = time.time() + 30
        while self.evaluate("document.readyState + '/' + (document.body ? "
                            "document.body.dataset.ready || '' : '')") != "complete/true":
            if time.time() > deadline:
                fail("the page's script did not finish (document.body's data-ready never set)")
            time.sleep(0.05)

    def click(self, x, y):
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left",
                      clickCount=1)

    def click_element(self, selector):
        """A real mouse click in the middle of the element (scrolled into view)."""
        box = self.evaluate(f"""(() => {{
            const e = document.querySelector({json.dumps(selector)});
            e.scrollIntoView({{block: "center"}});
            const r = e.getBoundingClientRect();
            return [r.left + r.width / 2, r.top + r.height / 2]; }})()""")
        self.click(*box)

    def problems(self, file_url):
        """Console errors, uncaught exceptions and requests for anything but the page."""
        self.call("Runtime.evaluate", expression="0")  # collect the events sent so far
        out = []
        for e in self.events:
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.exceptionThrown":
                out.append(f"uncaught exception: {params['exceptionDetails']}")
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                out.append(f"console error: {params.get('args')}")
            elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
                out.append(f"console error: {params['entry'].get('text')}")
            elif method == "Network.requestWillBeSent":
                url = params["request"]["url"]
                if url != file_url:
                    out.append(f"network request: {url}")
        return out

    def close(self):
        if getattr(self, "process", None) and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


class Tables(html.parser.HTMLParser):
    """The page's tables as served (before any script): per section id, the rows' cell texts."""

    def __init__(self):
        super().__init__()
        self.section, self.tables, self.cell, self.row, self.part = None, {}, None, None, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "section":
            self.section = attrs.get("id")
        elif tag in ("thead", "tbody", "tfoot"):
            self.part = tag
        elif tag == "tr":
            self.row = []
        elif tag in ("td", "th") and self.row is not None:
            self.cell = ""

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self.cell is not None:
            self.row.append(self.cell.strip())
            self.cell = None
        elif tag == "tr" and self.row is not None:
            table = self.tables.setdefault(self.section, {"thead": [], "tbody": [], "tfoot": []})
            table[self.part].append(self.row)
            self.row = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def number(text):
    m = re.match(r"#?(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?)(?:\s|$|\()", text.strip(), re.I)
    return float(m.group(1)) if m else None


def ascending_order(rows, column):
    """The rows' first cells once sorted by `column`: numbers by value, unknown ("-") last,
    words alphabetically, equal values in the page's order."""
    def key(item):
        i, row = item
        v = number(row[column])
        return (v is None, v if v is not None else 0, row[column] if v is None else "", i)
    return [row[0] for _, row in sorted(enumerate(rows), key=key)]


def check_outside_references(page):
    """Nothing but the file itself: no src or href but a #fragment, no url(), no @import."""
    for m in re.finditer(r"""\b(src|href)\s*=\s*["']?([^"'\s>]*)""", page):
        if not m.group(2).startswith("#"):
            fail(f"the page refers outside itself: {m.group(0)}")
    for pattern in (r"url\(", r"@import"):
        style = "\n".join(re.findall(r"<style>(.*?)</style>", page, re.S))
        if re.search(pattern, style):
            fail(f"the page's style refers outside it: {pattern}")


def check_dom(browser, page_path, results_path):
    page = page_path.read_text()
    check_outside_references(page)
    results = json.loads(results_path.read_text())
    data = json.loads(re.search(r'<script type="application/json" id="plot-data">(.*?)</script>',
                                page, re.S).group(1))
    plot_data = page_path.with_name("plot-data.json")
    if plot_data.exists() and json.loads(plot_data.read_text()) != data:
        fail(f"the page's JSON block is not the content of {plot_data}")
    tables = Tables()
    tables.feed(page)
    ranked = tables.tables.get("ranked-designs")
    candidates = results["candidates"]
    if not candidates:
        if browser.evaluate("document.getElementById('nothing-feasible') !== null") is not True:
            fail("a run with nothing feasible: the page does not say so (#nothing-feasible)")
    elif ranked is None or len(ranked["tbody"]) != len(candidates):
        fail(f"the served ranked table has {len(ranked['tbody']) if ranked else 0} rows, "
             f"results.json {len(candidates)} candidates")
    rows = browser.evaluate(
        "document.querySelectorAll('#ranked-designs table.data tbody tr').length")
    if rows != len(candidates):
        fail(f"{rows} rows in the ranked table after the scripts ran, {len(candidates)} candidates")
    baseline_rows = browser.evaluate(
        "document.querySelectorAll('#ranked-designs table.data tfoot tr.baseline').length")
    wanted_baseline = int(bool(candidates) and "baseline" in results
                          and "uncertainty" not in results)
    if baseline_rows != wanted_baseline:
        fail(f"{baseline_rows} baseline rows under the ranked table, wanted {wanted_baseline}")

    drawn = browser.evaluate("""Array.from(document.querySelectorAll('canvas')).map(c => {
        const chart = Chart.getChart(c);
        return chart ? [c.id, c.width, c.height, chart.data.datasets.length] : [c.id, 0, 0, 0];
        })""")
    if len(drawn) != len(data["plots"]):
        fail(f"{len(drawn)} canvases, {len(data['plots'])} plots in the page's data")
    for cid, width, height, datasets in drawn:
        if width < 100 or height < 100 or datasets == 0:
            fail(f"{cid}: no chart drawn ({width}x{height} px, {datasets} datasets)")

    if candidates:
        check_sorting(browser, ranked)
        check_filter(browser, ranked)
        check_selection(browser, data, tables)


def check_sorting(browser, ranked):
    """A click on a header orders the rows by it; a second click reverses the order."""
    headers = ranked["thead"][0]
    body = ranked["tbody"]
    column = next((c for c in range(1, len(headers))
                   if len({r[c] for r in body}) > 1 and number(body[0][c]) is not None), 0)
    selector = f"#ranked-designs table.data thead tr:first-child th:nth-child({column + 1})"
    order = "Array.from(document.querySelectorAll('#ranked-designs table.data tbody tr'))" \
            ".map(r => r.cells[0].textContent)"
    browser.click_element(selector)
    wanted = ascending_order(body, column)
    if browser.evaluate(order) != wanted:
        fail(f"after a click on '{headers[column]}' the ranks read {browser.evaluate(order)}, "
             f"sorted they are {wanted}")
    browser.click_element(selector)
    got = browser.evaluate(order)
    values = [number(r[column]) for r in sorted(body, key=lambda r: got.index(r[0]))]
    known = [v for v in values if v is not None]
    unknown_last = values[len(known):] == [None] * (len(values) - len(known))
    if known != sorted(known, reverse=True) or not unknown_last:
        fail(f"after a second click on '{headers[column]}' the values read {values}, "
             "not descending")
    browser.click_element("#ranked-designs table.data thead tr:first-child th:nth-child(1)")


def check_filter(browser, ranked):
    """The text filter keeps exactly the rows with the text in a cell."""
    needle = ranked["tbody"][-1][1]
    wanted = sum(1 for r in ranked["tbody"] if any(needle.lower() in c.lower() for c in r))
    shown = browser.evaluate(f"""(() => {{
        const f = document.getElementById('ranked-filter');
        f.value = {json.dumps(needle)};
        f.dispatchEvent(new Event('input'));
        const n = Array.from(document.querySelectorAll('#ranked-designs tbody tr'))
                       .filter(r => !r.hidden).length;
        f.value = '';
        f.dispatchEvent(new Event('input'));
        return n; }})()""")
    if shown != wanted:
        fail(f"the filter '{needle}' shows {shown} rows; {wanted} hold it")


def check_selection(browser, data, tables):
    """A click on the Pareto front's first point selects that group (and its rank, if it has
    one); without a front drawn, a click on the ranked table's second row adds it."""
    selected = "document.getElementById('selection').dataset"
    if browser.evaluate(f"{selected}.selected") != "1":
        fail("the rank-1 design is not selected at first: "
             f"{browser.evaluate(selected + '.selected')}")
    scatter = next((k for k, p in enumerate(data["plots"]) if p["kind"] == "scatter"), None)
    if scatter is None:
        if len(tables.tables["ranked-designs"]["tbody"]) < 2:
            return
        browser.click_element("#ranked-designs table.data tbody tr:nth-child(2)")
        second = tables.tables["ranked-designs"]["tbody"][1][0]
        if browser.evaluate(f"{selected}.selected") != f"1,{second}":
            fail(f"after a click on rank {second}'s row: "
                 f"{browser.evaluate(selected + '.selected')}")
        return
    browser.evaluate(f"document.getElementById('chart-{scatter}')"
                     ".scrollIntoView({block: 'center'})")
    where = f"""(() => {{
        const canvas = document.getElementById('chart-{scatter}');
        const chart = Chart.getChart(canvas);
        const k = chart.data.datasets.findIndex(d => d.style === 'front');
        const p = chart.getDatasetMeta(k).data[0];
        const r = canvas.getBoundingClientRect();
        return [r.left + p.x, r.top + p.y]; }})()"""
    # Chart.js lays a chart out again when its box changes size (a resize observer, run after
    # the scroll's layout): click once the point has stayed where it is.
    point = browser.evaluate(where)
    for _ in range(40):
        time.sleep(0.05)
        now = browser.evaluate(where)
        if now == point:
            break
        point = now
    browser.click(*point)
    pareto = tables.tables["pareto-front"]["tbody"]
    header = tables.tables["pareto-front"]["thead"][0]
    tooltip = browser.evaluate(f"""Chart.getChart(document.getElementById('chart-{scatter}'))
        .tooltip.body.flatMap(b => b.lines)""")
    first_value = f"{header[4]}: {pareto[0][4]}"  # after #, knee, ranked and designs
    if "Pareto group 1" not in tooltip or first_value not in tooltip:
        fail(f"hovering the front's first point shows {tooltip}; wanted 'Pareto group 1' and "
             f"'{first_value}'")
    ranked_column = header.index("ranked")
    rank = pareto[0][ranked_column].lstrip("#")
    wanted = "1" if rank in ("-", "1") else f"1,{rank}"
    if rank == "1":
        wanted = ""  # the rank-1 design was selected: the click drops it
    # Chart.js hands a canvas's events to the chart at the next animation frame: wait for it.
    deadline = time.time() + 5
    while browser.evaluate(f"{selected}.pareto || ''") == "" and time.time() < deadline:
        time.sleep(0.05)
    got = (browser.evaluate(f"{selected}.pareto"), browser.evaluate(f"{selected}.selected"))
    if got != ("1", wanted):
        fail(f"after a click on the front's first point: Pareto group {got[0]!r}, ranks {got[1]!r};"
             f" wanted group '1', ranks {wanted!r}")


def check_screenshot(browser, save):
    browser.call("Emulation.setDeviceMetricsOverride", width=1280, height=800,
                 deviceScaleFactor=1, mobile=False)
    browser.evaluate("(() => { const c = document.getElementById('charts');"
                     " if (c) window.scrollTo(0, c.offsetTop); })()")
    browser.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    png = base64.b64decode(browser.call("Page.captureScreenshot", format="png")["data"])
    width, height, pixels = decode_png(png)
    if (width, height) != (1280, 800):
        fail(f"the screenshot is {width}x{height}, not 1280x800")
    colours = set(pixels)
    white = sum(1 for p in pixels if p == (255, 255, 255))
    if len(colours) < 50 or white > 0.97 * len(pixels):
        fail(f"the screenshot looks blank: {len(colours)} colours, {white} of {len(pixels)} "
             "pixels white")
    if save:
        pathlib.Path(save).write_bytes(png)


def decode_png(png):
    """(width, height, [(r, g, b), ...]) of the screenshot, read with Pillow (Debian's
    python3-pil, which python3-matplotlib brings)."""
    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("RGB")
    return image.width, image.height, list(image.getdata())


def main():
    mode, args = (sys.argv[1], sys.argv[2:]) if len(sys.argv) > 2 else (None, [])
    if mode not in ("dom", "screenshot") or (mode == "dom" and len(args) % 2 != 0):
        print(__doc__, file=sys.stderr)
        return 2
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("check_report_html: chromium is not installed (apt-get install chromium); skipped")
        return SKIP
    pages = args[0::2] if mode == "dom" else args[:1]
    for page in pages:
        if not pathlib.Path(page).is_file():
            fail(f"{page}: no such file")
    browser = Browser(chromium)  # one browser for every page: it takes seconds to start
    try:
        for k, page in enumerate(pages):
            page = pathlib.Path(page).resolve()
            url = page.as_uri()
            browser.events.clear()
            browser.open(url)
            if mode == "dom":
                check_dom(browser, page, pathlib.Path(args[2 * k + 1]))
            else:
                check_screenshot(browser, args[1] if len(args) > 1 else None)
            problems = browser.problems(url)
            if problems:
                fail(f"{page}: " + "\n".join(problems))
            print(f"check_report_html: {mode}: {page} passed")
    finally:
        browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
