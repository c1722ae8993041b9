"""Every page of the built book, opened in headless Chromium as a reader sees it.

Runs after ``make book`` (``.ci/run`` builds the book before ``make test``); skipped, with
the reason, when there is no built book (``book/_build/html``) or no ``chromium`` /
``chromedriver`` (Debian packages ``chromium`` and ``chromium-driver``). For every page of
the table of contents (``book/_toc.yml``), at a 1400 x 2400 px window:

* no JavaScript console error (browser log level SEVERE);
* every image loaded (``naturalWidth > 0``);
* no table inside the main content's ``article`` (``.bd-article``) wider than the column:
  ``scrollWidth <= clientWidth + 1`` of the column for every ``table`` element;
* every animation has a caption. Contract with the chapter pages: an animation
  (``div.animation``, matplotlib's ``to_jshtml`` player) sits inside an element with the
  CSS class ``sq-animation`` that also contains a ``figcaption`` or ``.caption``;
* no test marker (``NBVAL_CHECK_OUTPUT``, ``NBVAL``) in the visible text;
* no request leaves ``file://``: every ``Network.requestWillBeSent`` URL of Chrome's
  performance log has scheme file, data, blob or about (the book must work offline);
* every in-book link to a section (``page.html#id``) names an id that exists on that page.

* nothing in the article reaches beyond the screen's right edge unless inside a horizontally
  scrolling container, and the page is no wider than the screen -- at 1400 px and again at a
  phone's 390 px (emulated viewport).

And, at both widths (issue 19):

* every chapter page (``ch4_*`` ... ``ch8_*``) opens with its verdict box
  (``.squeal-verdicts``, :mod:`squeal.chapters.verdicts`) above its first comparison table
  (``table.sq-comparison``), and has both;
* every figure has a numbered caption: each ``figure`` (and each image outside one, and each
  animation's ``.sq-animation`` box) has a ``figcaption`` / ``.caption`` starting with
  "Fig", "Figs", "Figure" or "Animation" and its number in the page's scheme (``4.7``,
  ``6.B``, ``M.1``, ``B.3``: chapter or page letter, dot, number or letter);
* no ``NaN``, no ``Warning``, no ``Traceback`` in the article's visible text or in any cell
  output (collapsed outputs included);
* no table cell whose text wraps inside a number (a number whose rendered text spans two
  lines), and no header cell that wraps inside a word.

A full-page screenshot of each page (window height = page height, at most 12000 px) is
saved as ``book/_build/screenshots/<page>.png``, and at 390 px as ``<page>-390px.png``; what the
issue-19 checks found, page by page and width by width, as ``content.json`` beside them. Before
the first page the browser opens the book's index once and discards its logs (a fresh profile's new-tab page and the theme's
first-visit notice are not the book's).
"""

import json
import re
import shutil
import tempfile
from pathlib import Path
from urllib.parse import urlsplit

import pytest
import yaml

BOOK = Path(__file__).resolve().parents[2] / "book"
HTML = BOOK / "_build" / "html"
SHOTS = BOOK / "_build" / "screenshots"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
WIDTH, HEIGHT, MAX_HEIGHT = 1400, 2400, 12000
OFFLINE_SCHEMES = {"file", "data", "blob", "about"}
MARKERS = ("NBVAL_CHECK_OUTPUT", "NBVAL")

webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")


def _pages():
    toc = yaml.safe_load((BOOK / "_toc.yml").read_text())
    pages = [toc["root"]]
    for part in toc.get("parts", []):
        pages += [c["file"] for c in part.get("chapters", [])]
    return pages


PAGES = _pages()


def _skip_reason():
    if not (HTML / "index.html").exists():
        return f"no built book at {HTML} (run `make book` first)"
    if not (Path(CHROMIUM).exists() and Path(CHROMEDRIVER).exists()):
        return "no chromium/chromedriver (Debian packages chromium and chromium-driver)"
    return None


pytestmark = pytest.mark.skipif(_skip_reason() is not None, reason=_skip_reason() or "")


@pytest.fixture(scope="module")
def browser(headless_chromium):
    driver = headless_chromium(WIDTH, HEIGHT, 120)
    SHOTS.mkdir(parents=True, exist_ok=True)
    # Warm-up: a fresh profile first shows Chrome's new-tab page (chrome:// requests) and the
    # theme logs once that it has no stored light/dark mode; neither is the book's doing.
    driver.get((HTML / "index.html").as_uri())
    driver.get("about:blank")
    driver.get_log("browser")
    driver.get_log("performance")
    return driver


_IDS = {}
#: pydata-sphinx-theme logs this (as an error) when the profile has no stored light/dark mode
#: yet: on a fresh profile's first page, or late, after the warm-up. It is not the book's.
_THEME_NOTICE = re.compile(r"pydata-sphinx-theme\.js.*Got invalid theme mode: \. Resetting to auto")


def _ids(page):
    if page not in _IDS:
        text = (HTML / page).read_text(encoding="utf-8", errors="replace")
        _IDS[page] = set(re.findall(r'\sid="([^"]+)"', text))
    return _IDS[page]


#: Elements of the article that reach beyond the viewport's right edge without a horizontally
#: scrolling container (no wider than the viewport) around them: [tag.class, right edge px].
OVERFLOW_JS = """
const vw = document.documentElement.clientWidth;
const art = document.querySelector('article.bd-article') || document.querySelector('article');
function scrolls(el) {
  for (let p = el.parentElement; p && p !== document.body; p = p.parentElement) {
    const s = getComputedStyle(p);
    if ((s.overflowX === 'auto' || s.overflowX === 'scroll') && p.getBoundingClientRect().right <= vw + 1)
      return true;
  }
  return false;
}
const out = [];
for (const el of (art ? art.querySelectorAll('*') : [])) {
  const r = el.getBoundingClientRect();
  if (r.width > 0 && r.right > vw + 1 && !scrolls(el))
    out.push([el.tagName.toLowerCase() + '.' + String(el.className).slice(0, 40), Math.round(r.right)]);
}
return {viewport: vw, page: document.documentElement.scrollWidth, overflow: out.slice(0, 10)};
"""
#: What the reader sees on a page, at the current width (issue 19): the verdict box and the first
#: comparison table (document y), figures without a numbered caption, NaN / Warning / Traceback
#: text, numbers and header words that wrap inside themselves.
CONTENT_JS = r"""
const art = document.querySelector('article.bd-article') || document.querySelector('article');
if (!art) return null;
const y = el => el ? Math.round(el.getBoundingClientRect().top + window.scrollY) : null;
const NUMBERED = /^\s*(Figs?\.?|Figures?|Animations?)\s*(\d+|[A-Z])(\.[0-9A-Za-z]+)?\b/;
const caption = el => { const c = el && el.querySelector('figcaption, .caption'); return c ? c.innerText.trim() : ''; };
const unnumbered = [];
for (const f of art.querySelectorAll('figure, div.figure'))
  if (!NUMBERED.test(caption(f))) unnumbered.push('figure: ' + (caption(f) || f.id || '(no caption)').slice(0, 60));
for (const i of art.querySelectorAll('img'))
  if (!i.closest('figure, div.figure, .sq-animation')) unnumbered.push('image without a figure: ' + i.src.slice(-50));
for (const a of art.querySelectorAll('div.animation')) {
  const box = a.closest('.sq-animation');
  if (!NUMBERED.test(caption(box))) unnumbered.push('animation: ' + (caption(box) || '(no caption)').slice(0, 60));
}
const texts = [art.innerText, ...[...art.querySelectorAll('.cell_output')].map(o => o.textContent)];
const bad = [];
for (const re of [/\bNaN\b/g, /\w*Warning\b/g, /Traceback/g])
  for (const t of texts)
    for (const m of t.matchAll(re)) {
      bad.push(t.slice(Math.max(0, m.index - 30), m.index + m[0].length + 30).replace(/\s+/g, ' '));
      if (bad.length > 12) break;
    }
function wrapped(cells, re) {
  const out = [];
  for (const cell of cells) {
    if (!cell.offsetParent || (cell.checkVisibility && !cell.checkVisibility({visibilityProperty: true})))
      continue;  // not shown (a collapsed output is laid out but hidden)
    const walk = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
    let n, hit = null;
    while (!hit && (n = walk.nextNode()))
      for (const m of n.data.matchAll(re)) {
        const r = document.createRange();
        r.setStart(n, m.index);
        r.setEnd(n, m.index + m[0].length);
        const tops = new Set([...r.getClientRects()].filter(b => b.width > 0).map(b => Math.round(b.top)));
        if (tops.size > 1) { hit = m[0]; break; }
      }
    if (hit) out.push(hit + ' in "' + (cell.innerText || '').trim().slice(0, 40) + '"');
    if (out.length >= 10) break;
  }
  return out;
}
const box = art.querySelector('.squeal-verdicts');
return {
  box: y(box), table: y(art.querySelector('table.sq-comparison')),
  unnumbered: unnumbered.slice(0, 12), bad: [...new Set(bad)].slice(0, 12),
  number_wraps: wrapped(art.querySelectorAll('td, th'), /(?<![\w.,])[-+\u2212]?\d[\d,.]*(?:[eE][-+]?\d+)?%?/g),
  header_wraps: wrapped(art.querySelectorAll('th'), /\S{2,}/g),
};
"""
#: A phone's viewport (CSS px), emulated through the DevTools protocol (a headless window
#: cannot be made narrower than about 500 px).
PHONE = dict(width=390, height=844, deviceScaleFactor=1, mobile=True)


@pytest.fixture(scope="module")
def visited(browser):
    """Open every page once; collect what the assertions need."""
    out = {}
    for page in PAGES:
        browser.set_window_size(WIDTH, HEIGHT)
        browser.get_log("browser")
        browser.get_log("performance")
        browser.get((HTML / f"{page}.html").as_uri())
        browser.execute_script("return document.readyState")
        res = browser.execute_script("""
            const art = document.querySelector('article.bd-article') || document.querySelector('article');
            const col = art ? art.clientWidth : document.body.clientWidth;
            const tables = art ? [...art.querySelectorAll('table')] : [];
            return {
              images: [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src.slice(0, 120)),
              column: col,
              wide: tables.filter(t => t.scrollWidth > col + 1).map(t => [t.scrollWidth,
                     (t.innerText || '').slice(0, 60)]),
              animations: [...document.querySelectorAll('div.animation')].map(a => {
                 const box = a.closest('.sq-animation');
                 return !!(box && box.querySelector('figcaption, .caption'));
              }),
              text: document.body.innerText,
              links: [...document.querySelectorAll('a[href*="#"]')].map(a => a.getAttribute('href')),
              height: Math.max(document.body.scrollHeight, document.documentElement.scrollHeight),
            };""")
        res["overflow"] = browser.execute_script(OVERFLOW_JS)
        res["content"] = browser.execute_script(CONTENT_JS)
        res["console"] = [e["message"] for e in browser.get_log("browser")
                          if e["level"] == "SEVERE" and not _THEME_NOTICE.search(e["message"])]
        urls = []
        for entry in browser.get_log("performance"):
            msg = json.loads(entry["message"])["message"]
            if msg.get("method") == "Network.requestWillBeSent":
                urls.append(msg["params"]["request"]["url"])
        res["requests"] = urls
        browser.set_window_size(WIDTH, min(int(res["height"]) + 100, MAX_HEIGHT))
        browser.save_screenshot(str(SHOTS / f"{page}.png"))
        out[page] = res
    return out


@pytest.fixture(scope="module")
def on_phone(browser, visited):
    """Every page again at a phone's width (390 px): overflow and a full-page screenshot."""
    out = {}
    browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", PHONE)
    try:
        for page in PAGES:
            browser.get((HTML / f"{page}.html").as_uri())
            browser.execute_script("return document.readyState")
            out[page] = {"overflow": browser.execute_script(OVERFLOW_JS),
                         "content": browser.execute_script(CONTENT_JS)}
            height = browser.execute_script("return document.documentElement.scrollHeight")
            browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride",
                                    dict(PHONE, height=min(int(height), MAX_HEIGHT)))
            browser.save_screenshot(str(SHOTS / f"{page}-390px.png"))
            browser.execute_cdp_cmd("Emulation.setDeviceMetricsOverride", PHONE)
    finally:
        browser.execute_cdp_cmd("Emulation.clearDeviceMetricsOverride", {})
    return out


@pytest.mark.parametrize("page", PAGES)
def test_nothing_wider_than_the_screen_at_1400px(visited, page):
    r = visited[page]["overflow"]
    assert r["overflow"] == [] and r["page"] <= r["viewport"], r


@pytest.mark.parametrize("page", PAGES)
def test_nothing_wider_than_the_screen_on_a_phone(on_phone, page):
    r = on_phone[page]["overflow"]
    assert r["viewport"] == PHONE["width"]
    assert r["overflow"] == [] and r["page"] <= r["viewport"], r


@pytest.mark.parametrize("page", PAGES)
def test_no_javascript_errors(visited, page):
    assert visited[page]["console"] == []


@pytest.mark.parametrize("page", PAGES)
def test_every_image_loads(visited, page):
    assert visited[page]["images"] == []


@pytest.mark.parametrize("page", PAGES)
def test_no_table_wider_than_the_column(visited, page):
    r = visited[page]
    assert r["wide"] == [], f"column {r['column']} px; tables (scrollWidth, start): {r['wide']}"


@pytest.mark.parametrize("page", PAGES)
def test_every_animation_has_a_caption(visited, page):
    anims = visited[page]["animations"]
    assert all(anims), (f"{anims.count(False)} of {len(anims)} animations are not inside a "
                        "'.sq-animation' element with a figcaption/.caption")


@pytest.mark.parametrize("page", PAGES)
def test_no_test_markers_visible(visited, page):
    text = visited[page]["text"]
    assert not [m for m in MARKERS if m in text]


@pytest.mark.parametrize("page", PAGES)
def test_no_request_leaves_file(visited, page):
    away = [u for u in visited[page]["requests"] if urlsplit(u).scheme not in OFFLINE_SCHEMES]
    assert away == []


@pytest.mark.parametrize("page", PAGES)
def test_section_links_resolve(visited, page):
    broken = []
    for href in visited[page]["links"]:
        target, _, frag = href.partition("#")
        if not frag or "://" in target or not target.endswith(".html") and target:
            continue
        name = target or f"{page}.html"
        if (HTML / name).exists() and frag not in _ids(name):
            broken.append(href)
    assert broken == []


WIDTHS = ("1400px", "390px")
CHAPTER_PAGES = [p for p in PAGES if re.match(r"ch\d_", p)]


@pytest.fixture(scope="module")
def content(visited, on_phone):
    """``{(page, width): what CONTENT_JS found}`` at 1400 px and at 390 px."""
    out = {(p, "1400px"): visited[p]["content"] for p in PAGES}
    out.update({(p, "390px"): on_phone[p]["content"] for p in PAGES})
    (SHOTS / "content.json").write_text(json.dumps({f"{p} {w}": c for (p, w), c in out.items()}, indent=1,
                                                   ensure_ascii=False))
    return out


def test_the_chapter_pages_are_in_the_table_of_contents():
    assert [p[:3] for p in CHAPTER_PAGES] == ["ch4", "ch5", "ch6", "ch7", "ch8"]


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", CHAPTER_PAGES)
def test_each_chapter_opens_with_its_verdict_box(content, page, width):
    c = content[page, width]
    assert c["box"] is not None, "no verdict box (.squeal-verdicts)"
    assert c["table"] is not None, "no comparison table (table.sq-comparison)"
    assert c["box"] < c["table"], f"verdict box at y = {c['box']} px, first comparison table at {c['table']} px"


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", PAGES)
def test_every_figure_has_a_numbered_caption(content, page, width):
    found = content[page, width]["unnumbered"]
    assert found == [], found


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", PAGES)
def test_no_nan_warning_or_traceback_text(content, page, width):
    found = content[page, width]["bad"]
    assert found == [], found


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", PAGES)
def test_no_number_wraps_inside_a_table_cell(content, page, width):
    found = content[page, width]["number_wraps"]
    assert found == [], found


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page", PAGES)
def test_no_header_word_wraps(content, page, width):
    found = content[page, width]["header_wraps"]
    assert found == [], found
