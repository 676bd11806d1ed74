"""Every page of the built book in a real browser (headless Chromium through Playwright).

Fails on untypeset math or a MathJax error, a broken image, a console error, or any request
that would leave the machine. Chromium is Debian's (``.ci/run`` installs it); Playwright
drives it without downloading a browser of its own.
"""

import functools
import http.server
import shutil
import threading
from urllib.parse import urlparse

import pytest
from test_book import toc_files

pytestmark = pytest.mark.browser

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
# Chromium's own background traffic (updates, sync, safe browsing) is switched off, so any
# request that is not to the local server comes from the book.
FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-default-apps",
]

MATH_STATE = """async () => {
  const math = Array.from(document.querySelectorAll('.math'));
  if (math.length === 0) return {loaded: true, total: 0, untypeset: 0, errors: []};
  if (!window.MathJax || !MathJax.startup) return {loaded: false};
  await MathJax.startup.promise;
  return {
    loaded: true,
    total: math.length,
    untypeset: math.filter(m => !m.querySelector('mjx-container')).length,
    errors: Array.from(document.querySelectorAll('mjx-merror'))
      .map(e => e.getAttribute('data-mjx-error')),
  };
}"""

BROKEN_IMAGES = """() => Array.from(document.images)
  .filter(i => !i.complete || i.naturalWidth === 0).map(i => i.src)"""


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server(built_book):
    handler = functools.partial(QuietHandler, directory=str(built_book))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api")
    if not shutil.which(CHROMIUM):
        pytest.fail(f"Chromium not found at {CHROMIUM}: .ci/run installs Debian's chromium")
    with sync_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
        yield b
        b.close()


@pytest.mark.parametrize("page_name", toc_files())
def test_page_renders_offline(server, browser, page_name):
    context = browser.new_context()
    # generous: a page with many figures on a loaded two-core machine takes seconds
    context.set_default_timeout(120_000)
    page = context.new_page()
    outside, console = [], []

    def route(r):
        if urlparse(r.request.url).hostname == "127.0.0.1":
            r.continue_()
        else:
            outside.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    page.on("console", lambda m: console.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: console.append(str(e)))
    response = page.goto(f"{server}/{page_name}.html", wait_until="load")
    assert response.status == 200
    math = page.evaluate(MATH_STATE)
    broken = page.evaluate(BROKEN_IMAGES)
    page.wait_for_load_state("networkidle")
    context.close()
    assert not outside, f"requests leaving the machine: {outside}"
    assert not console, f"console errors: {console}"
    assert not broken, f"broken images: {broken}"
    assert math["loaded"], "MathJax did not load"
    assert math["untypeset"] == 0, f"{math['untypeset']} of {math['total']} formulas untypeset"
    assert not math["errors"], f"MathJax errors: {math['errors']}"
