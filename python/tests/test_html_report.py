"""report.html in a real browser (issue 22): headless Chromium opens the page
that `awd compare` wrote for a short manoeuvre; it loads with no console
message, holds every table of report.md and every figure inline, its side
bar reaches every manoeuvre, a click sorts a table, and its screenshot is not
blank. With AWD_UPDATE_SCREENSHOT=1 the screenshot is also written to
docs/img/report.png (the README's picture)."""

from __future__ import annotations

import json
import os
import re
import shutil

import pytest

import html_check
from conftest import REPO, SHORT_STRAIGHT, run_cli

README_SHOT = REPO / "docs" / "img" / "report.png"


@pytest.fixture(scope="module")
def browser():
    b = html_check.chromium()
    if b is None:
        if os.environ.get("CI"):
            pytest.fail("no chromium: .ci/run installs Debian's chromium")
        pytest.skip("no chromium (apt-get install chromium)")
    return b


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    d = tmp_path_factory.mktemp("html")
    (d / "short.toml").write_text(SHORT_STRAIGHT)
    run_cli("compare", "--manoeuvre", str(d / "short.toml"), "--out", str(d / "out"))
    return d / "out"


def test_the_page_loads_and_holds_every_table_figure_and_manoeuvre(browser, out):
    """Reference: report.md (its tables, its image links) and summary.json
    (its manoeuvres). Bug caught: a script error, a network load refused by
    the page's policy, a figure left as a link, a table or a manoeuvre
    missing, a side-bar link to no anchor."""
    dom, console = html_check.dump_dom(browser, out / "report.html")
    assert console == [], console
    page = html_check.parse(dom)
    assert page.body.get("data-ready") == "1", "the page's script did not run to its end"
    assert page.external == []
    md = (out / "report.md").read_text()
    md_tables = len(re.findall(r"^\|[-:|]+\|$", md, flags=re.M))
    assert md_tables > 0 and len(page.tables) == md_tables, (len(page.tables), md_tables)
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    assert images and sorted(page.figures) == sorted(images)
    assert page.svgs == len(images)
    summary = json.loads((out / "summary.json").read_text())
    names = [m["name"] for m in summary["manoeuvres"]]
    assert page.nav_links == [f"#{n}" for n in names]
    assert all(link[1:] in page.ids for link in page.nav_links)


def test_a_click_sorts_a_table(browser, out, tmp_path):
    """Reference: the order of the clicked column's values. Bug caught: the
    sort script not attached, sorting text where the column is numbers, or
    a second click not reversing."""
    html = (out / "report.html").read_text()
    probe = (
        "<script>var t=document.querySelectorAll('main table')[1];"
        "var th=t.tHead.rows[0].cells[1];th.click();"
        "document.body.setAttribute('data-asc',Array.prototype.map.call(t.tBodies[0].rows,"
        "function(r){return r.cells[1].textContent;}).join(','));th.click();"
        "document.body.setAttribute('data-desc',Array.prototype.map.call(t.tBodies[0].rows,"
        "function(r){return r.cells[1].textContent;}).join(','));</script></body>"
    )
    page_file = tmp_path / "report.html"
    page_file.write_text(html.replace("</body>", probe))
    dom, console = html_check.dump_dom(browser, page_file)
    assert console == [], console
    body = html_check.parse(dom).body
    asc, desc = body["data-asc"].split(","), body["data-desc"].split(",")
    assert len(asc) == 5 and asc == sorted(asc) and desc == asc[::-1], (asc, desc)


def test_the_screenshot_is_not_blank(browser, out, tmp_path):
    """Reference: pixel statistics of the rendered page (a blank or
    one-colour page has near-zero spread and few colours). Bug caught: a
    page that renders nothing (a broken style, a script that empties it).
    The check itself fails on a blank page."""
    shot = tmp_path / "report.png"
    assert html_check.screenshot(browser, out / "report.html", shot) == []
    assert html_check.not_blank(shot), html_check.pixel_stats(shot)
    blank = tmp_path / "blank.html"
    blank.write_text("<!DOCTYPE html><html><body></body></html>")
    blank_shot = tmp_path / "blank.png"
    html_check.screenshot(browser, blank, blank_shot)
    assert not html_check.not_blank(blank_shot), html_check.pixel_stats(blank_shot)
    if os.environ.get("AWD_UPDATE_SCREENSHOT") == "1":
        README_SHOT.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(shot, README_SHOT)


def test_console_errors_are_caught(browser, tmp_path):
    """Reference: Chromium's console log. Bug caught: a checker that reads
    no console (every page would pass)."""
    p = tmp_path / "err.html"
    p.write_text("<!DOCTYPE html><html><body><script>undefinedFunction();</script></body></html>")
    _, console = html_check.dump_dom(browser, p)
    assert any("undefinedFunction" in m for m in console), console
