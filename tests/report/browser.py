"""Headless Debian chromium driven by Selenium through Debian's chromedriver (never a downloaded
browser build): found on PATH or skipped with the reason."""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import pytest

CHROMIUM_FLAGS = (
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-dev-shm-usage",
    "--window-size=1500,1100",
)


def chromium_or_skip() -> tuple[str, str]:
    """(browser, driver) paths, or skip naming what is missing."""
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    driver = shutil.which("chromedriver")
    missing = [n for n, p in (("chromium", browser), ("chromium-driver", driver)) if p is None]
    if missing:
        pytest.skip(
            f"Debian package(s) {', '.join(missing)} not installed "
            "(.ci/system-packages.txt; `make test` installs them as root)"
        )
    try:
        import selenium  # noqa: F401
    except ImportError:
        pytest.skip("selenium is not installed (pip install -e '.[report]')")
    return browser, driver  # type: ignore[return-value]


@contextmanager
def headless_chromium() -> Iterator[Any]:
    """One browser with a fresh profile; its console log is readable through get_log('browser')."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    browser, driver = chromium_or_skip()
    profile = tempfile.mkdtemp(prefix="worlds-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = browser
    for flag in (*CHROMIUM_FLAGS, f"--user-data-dir={profile}"):
        opts.add_argument(flag)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(driver), options=opts)
    d.set_page_load_timeout(30)
    d.set_script_timeout(10)
    try:
        yield d
    finally:
        d.quit()  # stops chromedriver and the browser processes it started
        shutil.rmtree(profile, ignore_errors=True)


def console_errors(d: Any) -> list[dict[str, Any]]:
    """Console messages at error level (script errors, CSP violations, failed loads)."""
    return [e for e in d.get_log("browser") if e.get("level") in ("SEVERE", "ERROR")]
