"""The Explore notebook in a real JupyterLab, driven by headless Chromium (Selenium).

Starts JupyterLab on 127.0.0.1 at a free port without a token (a throw-away server for this
test only, in a temporary copy of ``book/explore.ipynb``, stopped by its pid afterwards),
opens the notebook, runs every cell (*Run -> Run All Cells*), waits for the live explorer,
moves the K_c slider with the keyboard as a reader would, then moves it back to 300 MN/m and
switches the root locus to mu, and checks that

* the explorer's figure (a PNG image) changes and its status line follows the slider;
* over mu the mode list names thesis letters (the §8.3 letters of Ch 8);
* no cell shows an error and the explorer's status line reports none (the kernel);
* the browser console has no error (log level SEVERE);
* no request leaves 127.0.0.1 (the lab, its widgets and plotly work offline).

Skipped, with the reason, without chromium / chromedriver (Debian packages ``chromium`` and
``chromium-driver``) or JupyterLab. About 3-5 minutes (the kernel builds the model twice and runs the Ch 8 mu case once).
"""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path
from urllib.parse import urlsplit

import pytest

from squeal.chapters.ch8.tables import mu_references

BOOK = Path(__file__).resolve().parents[2] / "book"
NOTEBOOK = BOOK / "explore.ipynb"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
JUPYTER = Path(sys.executable).with_name("jupyter")
LOCAL = {"127.0.0.1", "localhost"}
# chrome:// is the fresh profile's own new-tab page (the browser's, not the lab's)
OFFLINE_SCHEMES = {"data", "blob", "about", "chrome", "chrome-untrusted"}

webdriver = pytest.importorskip("selenium.webdriver", reason="selenium is not installed")


def _skip_reason():
    if not (Path(CHROMIUM).exists() and Path(CHROMEDRIVER).exists()):
        return "no chromium/chromedriver (Debian packages chromium and chromium-driver)"
    try:
        import jupyterlab  # noqa: F401
    except ImportError:
        return "jupyterlab is not installed"
    if not JUPYTER.exists():
        return f"no jupyter command beside {sys.executable}"
    return None


pytestmark = pytest.mark.skipif(_skip_reason() is not None, reason=_skip_reason() or "")


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def lab():
    work = Path(tempfile.mkdtemp(prefix="squeal-lab-"))
    shutil.copy(NOTEBOOK, work / NOTEBOOK.name)
    port = _free_port()
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1",
               JUPYTER_CONFIG_DIR=str(work / ".jupyter"), JUPYTER_RUNTIME_DIR=str(work / ".runtime"))
    log = open(work / "lab.log", "w")
    proc = subprocess.Popen(
        [str(JUPYTER), "lab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
         "--port-retries=0", f"--notebook-dir={work}", "--allow-root",
         "--IdentityProvider.token=", "--ServerApp.password=", "--ServerApp.disable_check_xsrf=True",
         "--ServerApp.open_browser=False"],
        stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    try:
        for _ in range(240):
            try:
                urllib.request.urlopen(f"{url}/api/status", timeout=2)
                break
            except OSError:
                if proc.poll() is not None:
                    raise RuntimeError((work / "lab.log").read_text())
                time.sleep(0.5)
        else:
            raise RuntimeError("JupyterLab did not start in 120 s")
        yield url, work
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
        log.close()
        shutil.rmtree(work, ignore_errors=True)


@pytest.fixture(scope="module")
def browser(headless_chromium):
    return headless_chromium(1400, 1800, 180)


def _wait(cond, timeout, what):
    t0 = time.time()
    while time.time() - t0 < timeout:
        out = cond()
        if out:
            return out
        time.sleep(1.0)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


def _menu(driver, top, item):
    from selenium.webdriver.common.by import By

    bar = [e for e in driver.find_elements(By.CSS_SELECTOR, ".lm-MenuBar-itemLabel") if e.text == top]
    bar[0].click()
    entry = _wait(lambda: [e for e in driver.find_elements(By.CSS_SELECTOR, ".lm-Menu-itemLabel")
                           if e.text == item], 30, f"menu item {item!r}")
    entry[0].click()


@pytest.fixture(scope="module")
def session(lab, browser):
    """Open the notebook, run it, move the K_c slider; collect what the assertions need."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    url, _ = lab
    d = browser
    d.get(f"{url}/lab/tree/explore.ipynb")
    _wait(lambda: d.find_elements(By.CSS_SELECTOR, ".jp-Notebook .jp-Cell"), 180, "the notebook")
    _wait(lambda: d.execute_script("return document.querySelectorAll('.jp-Cell').length > 3"),
          60, "the cells")
    time.sleep(5)                                   # kernel start
    _menu(d, "Run", "Run All Cells")
    img = _wait(lambda: d.find_elements(By.CSS_SELECTOR, ".sq-explorer-figure"), 900,
                "the live explorer")[0]
    _wait(lambda: (img.get_attribute("src") or "").startswith("blob:") or
          len(img.get_attribute("src") or "") > 100, 120, "its first figure")
    status = d.find_element(By.CSS_SELECTOR, ".sq-explorer-status")
    before = dict(src=img.get_attribute("src"), status=status.text)
    handle = [h for h in d.find_elements(By.CSS_SELECTOR, ".sq-explorer .widget-slider .noUi-handle")]
    kc_handle = handle[1]                            # sliders: mu, K_c, K_s, modulus
    d.execute_script("arguments[0].scrollIntoView({block: 'center'});", kc_handle)
    kc_handle.click()
    for _ in range(5):                               # 5 steps of 10 MN/m: 300 -> 350
        kc_handle.send_keys(Keys.ARROW_RIGHT)
    _wait(lambda: "K_c = 350 MN/m" in status.text, 300, "the explorer to follow the slider")
    after = dict(src=img.get_attribute("src"), status=status.text)
    # back to 300 MN/m, the K_c of §8.3, and the root locus over mu: the Ch 8 letters
    kc_handle.click()
    for _ in range(5):
        kc_handle.send_keys(Keys.ARROW_LEFT)
    _wait(lambda: "K_c = 300 MN/m" in status.text, 300, "the slider back at 300 MN/m")
    mu_button = [b for b in d.find_elements(By.CSS_SELECTOR, ".sq-explorer .widget-toggle-button")
                 if b.text.strip() == "μ"][0]
    d.execute_script("arguments[0].scrollIntoView({block: 'center'});", mu_button)
    mu_button.click()

    _wait(lambda: "root locus over μ" in status.text, 900, "the root locus over mu")
    mu_status = status.text
    mu_modes = [o.get_attribute("textContent") for o in
                d.find_elements(By.CSS_SELECTOR, ".sq-explorer .widget-dropdown select option")]
    errors = [e.text[:300] for e in d.find_elements(
        By.CSS_SELECTOR, ".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr'],"
                         " .jp-RenderedText[data-mime-type='application/vnd.jupyter.error']")]
    console = [e["message"] for e in d.get_log("browser") if e["level"] == "SEVERE"]
    urls = []
    for entry in d.get_log("performance"):
        msg = json.loads(entry["message"])["message"]
        if msg.get("method") == "Network.requestWillBeSent":
            urls.append(msg["params"]["request"]["url"])
    d.save_screenshot(str(Path(tempfile.gettempdir()) / "squeal-explore-lab.png"))
    return dict(before=before, after=after, errors=errors, console=console, urls=urls,
                mu_modes=mu_modes, mu_status=mu_status)


def test_slider_redraws_the_figure(session):
    assert session["after"]["src"] != session["before"]["src"]
    assert "K_c = 300 MN/m" in session["before"]["status"]
    assert "K_c = 350 MN/m" in session["after"]["status"]


def test_mu_locus_shows_the_ch8_letters(session):
    """Over mu at K_c = 300 MN/m the mode list names the §8.3 letters the Ch 8 tables match."""
    named = {t.rsplit("(", 1)[1].rstrip(")") for t in session["mu_modes"] if t.endswith(")")}
    assert named and named <= set(mu_references())
    assert "K_c = 300 MN/m" in session["mu_status"] and "error" not in session["mu_status"].lower()


def test_no_error_in_the_kernel(session):
    assert session["errors"] == []
    assert "error" not in session["after"]["status"].lower()


def test_no_error_in_the_browser_console(session):
    assert session["console"] == []


def test_no_request_leaves_the_machine(session):
    away = [u for u in session["urls"]
            if urlsplit(u).scheme not in OFFLINE_SCHEMES and urlsplit(u).hostname not in LOCAL]
    assert away == []
