"""Open a report.html in headless Chromium (Debian's `chromium`) and read
back what a person would see: the DOM after the page's script ran, the
console's messages, and a screenshot judged by pixel statistics (Pillow).
Used by test_html_report.py; run alone as
`python html_check.py report.html shot.png` to take a screenshot."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from html.parser import HTMLParser
from pathlib import Path

from PIL import Image, ImageStat

#: Browser window of the screenshot [px].
WINDOW = (1400, 1000)
#: Wall-clock budget of one browser run [s].
BROWSER_TIMEOUT_S = 120
#: A non-blank screenshot: grey-level standard deviation above this [0-255] ...
MIN_STDDEV = 10.0
#: ... and at least this many distinct colours.
MIN_COLOURS = 16
#: Chromium's console lines on stderr with --enable-logging=stderr.
CONSOLE = re.compile(r":CONSOLE[:(]\d*\)?\]? (.*)")


def chromium() -> str | None:
    """The browser binary, or None."""
    return shutil.which("chromium") or shutil.which("chromium-browser")


def _run(browser: str, page: Path, *flags: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
         "--enable-logging=stderr", "--v=0", f"--window-size={WINDOW[0]},{WINDOW[1]}",
         *flags, page.resolve().as_uri()],
        capture_output=True, text=True, timeout=BROWSER_TIMEOUT_S,
    )


def console_messages(stderr: str) -> list[str]:
    """The page's console messages (errors, warnings, CSP refusals) in Chromium's log."""
    return [m.group(1) for m in map(CONSOLE.search, stderr.splitlines()) if m]


def dump_dom(browser: str, page: Path) -> tuple[str, list[str]]:
    """The DOM after the page's scripts ran, and the console's messages."""
    p = _run(browser, page, "--dump-dom")
    if p.returncode != 0:
        raise RuntimeError(f"chromium exited {p.returncode}: {p.stderr[-2000:]}")
    return p.stdout, console_messages(p.stderr)


def screenshot(browser: str, page: Path, png: Path) -> list[str]:
    """Take a screenshot of the page's first window; the console's messages."""
    p = _run(browser, page, f"--screenshot={png.resolve()}")
    if p.returncode != 0 or not png.is_file():
        raise RuntimeError(f"chromium exited {p.returncode}, no screenshot: {p.stderr[-2000:]}")
    return console_messages(p.stderr)


def pixel_stats(png: Path) -> tuple[float, int]:
    """(grey-level standard deviation, number of distinct colours) of an image."""
    with Image.open(png) as im:
        rgb = im.convert("RGB")
        colours = rgb.getcolors(maxcolors=1 << 24)
        return ImageStat.Stat(rgb.convert("L")).stddev[0], len(colours or [])


def not_blank(png: Path) -> bool:
    stddev, colours = pixel_stats(png)
    return stddev > MIN_STDDEV and colours >= MIN_COLOURS


@dataclass
class Page(HTMLParser):
    """What the DOM holds: tables (header and row texts), ids, links,
    inline SVGs, figures, and the body's attributes."""

    tables: list[dict] = field(default_factory=list)
    ids: set[str] = field(default_factory=set)
    nav_links: list[str] = field(default_factory=list)
    svgs: int = 0
    figures: list[str] = field(default_factory=list)
    body: dict = field(default_factory=dict)
    external: list[str] = field(default_factory=list)

    def __post_init__(self):
        HTMLParser.__init__(self)
        self._cell: list[str] | None = None
        self._row: list[str] | None = None
        self._in_head = False
        self._in_nav = False
        self._caption: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        for k in ("src", "href"):
            v = a.get(k) or ""
            if re.match(r"^(https?:)?//", v):
                self.external.append(v)
        if tag == "body":
            self.body = a
        elif tag == "nav":
            self._in_nav = True
        elif tag == "a" and self._in_nav:
            self.nav_links.append(a.get("href", ""))
        elif tag == "svg":
            self.svgs += 1
        elif tag == "figcaption":
            self._caption = []
        elif tag == "table":
            self.tables.append({"header": [], "rows": []})
        elif tag == "thead":
            self._in_head = True
        elif tag == "tr":
            self._row = []
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag == "nav":
            self._in_nav = False
        elif tag == "figcaption" and self._caption is not None:
            self.figures.append("".join(self._caption).strip())
            self._caption = None
        elif tag == "thead":
            self._in_head = False
        elif tag in ("td", "th") and self._cell is not None and self._row is not None:
            self._row.append("".join(self._cell).strip())
            self._cell = None
        elif tag == "tr" and self._row is not None and self.tables:
            t = self.tables[-1]
            if self._in_head:
                t["header"] = self._row
            else:
                t["rows"].append(self._row)
            self._row = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)
        if self._caption is not None:
            self._caption.append(data)


def parse(dom: str) -> Page:
    p = Page()
    p.feed(dom)
    return p


if __name__ == "__main__":
    browser = chromium()
    if not browser:
        sys.exit("no chromium")
    msgs = screenshot(browser, Path(sys.argv[1]), Path(sys.argv[2]))
    print("console:", msgs, "stats:", pixel_stats(Path(sys.argv[2])))
