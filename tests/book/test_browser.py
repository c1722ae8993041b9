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

A full-page screenshot of each page (window height = page height, at most 12000 px) is
saved as ``book/_build/screenshots/<page>.png``, and at 390 px as ``<page>-390px.png``. Before the first page the browser opens the
book's index once and discards its logs (a fresh profile's new-tab page and the theme's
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
            out[page] = browser.execute_script(OVERFLOW_JS)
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
    r = on_phone[page]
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
