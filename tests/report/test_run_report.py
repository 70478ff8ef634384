"""`worlds report`: a real demo mission's report, loaded from file:// in headless chromium."""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

import pytest

from tests.report.browser import chromium_or_skip, console_errors, headless_chromium
from worlds_flow.cli import main as cli_main
from worlds_flow.paths import REPO_ROOT

MISSION = REPO_ROOT / "configs" / "missions" / "helsinki_yellow_suv.yaml"


@pytest.fixture(scope="module")
def run_report(tmp_path_factory: pytest.TempPathFactory):
    """Run the demo mission once, drop map.png (a report must not need it), write the report."""
    from worlds_flow.report.html import write_run_report
    from worlds_flow.runner import run_mission
    from worlds_flow.runs import inspect_run

    base = tmp_path_factory.mktemp("report")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_RUNS", str(base / "runs"))
        mp.setenv("WORLDS_CACHE", str(base / "cache"))
        r = run_mission(MISSION, "report-demo")
        Path(r.run_dir, "map.png").unlink(missing_ok=True)
        info = inspect_run("report-demo")
        out = write_run_report("report-demo", base / "report-demo.html")
    return {"result": r, "info": info, "html": out, "base": base}


def test_report_is_self_contained(run_report) -> None:
    text = run_report["html"].read_text(encoding="utf-8")
    # no fetch of any kind: no external scripts, styles or images, and a CSP that forbids them
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", text)
    assert "url(http" not in text and "@import" not in text
    assert "default-src 'none'" in text
    data = json.loads(
        re.search(r'<script id="run-data" type="application/json">(.*?)</script>', text, re.S)[1]
    )
    info = run_report["info"]
    assert data["run_id"] == "report-demo"
    assert len(data["stops"]) == len(info["observations"]) == run_report["result"].stops
    assert all(s["image"].startswith("data:image/jpeg;base64,") for s in data["stops"])
    # every object the run names has its SWS Inspect record (with neighbours) in the page
    for rsn in info["reasoners"]:
        for oid, _ in rsn["candidates_now"]:
            assert data["map"]["records"][oid]["id"] == oid
    assert (
        data["map"]["records"][run_report["result"].target_id]["evidence"]["observation_count"] > 0
    )


@pytest.fixture(scope="module")
def page(run_report):
    chromium_or_skip()
    with headless_chromium() as d:
        d.get(run_report["html"].resolve().as_uri())
        yield d


def test_browser_no_console_errors_and_map_counts(page, run_report) -> None:
    from selenium.webdriver.common.by import By

    assert console_errors(page) == []
    info = run_report["info"]
    planned = sum(len(t["stops"]) for t in info["tours"])
    stops = page.find_elements(By.CSS_SELECTOR, "#map .stop")
    assert len(stops) == planned == run_report["result"].stops
    assert len(page.find_elements(By.CSS_SELECTOR, "#map .stop.planned")) == 0  # all flown
    expected_cands = sum(len(r["candidates_now"]) for r in info["reasoners"])
    assert len(page.find_elements(By.CSS_SELECTOR, "#map .candidate")) == expected_cands > 0
    assert len(page.find_elements(By.CSS_SELECTOR, "#map .runtime")) == len(info["runtime_nodes"])
    assert page.find_elements(By.CSS_SELECTOR, "#map #start")
    assert page.find_elements(By.CSS_SELECTOR, "#map #target")
    assert page.find_elements(By.CSS_SELECTOR, "#map #truth")  # the demo mission names its target
    cards = page.find_elements(By.CSS_SELECTOR, "#stops .stop-card")
    assert len(cards) == len(info["observations"])
    # one usage row per accounted role, one timeline row per checkpoint, one row per decision
    usage = page.find_elements(By.CSS_SELECTOR, "#usage > table tbody tr")
    roles = [k for k in run_report["result"].usage if k != "stages"]
    assert len(usage) == len(roles) > 0
    assert len(page.find_elements(By.CSS_SELECTOR, "#timeline tbody tr")) >= len(info["history"])
    judge_rows = page.find_elements(By.CSS_SELECTOR, "#judge table")[0]
    assert len(judge_rows.find_elements(By.CSS_SELECTOR, "tbody tr")) == len(info["decisions"])


def test_browser_click_stop_shows_its_image_and_verdicts(page, run_report) -> None:
    from selenium.webdriver.common.by import By

    info = run_report["info"]
    ref = info["observations"][0]["ref"]
    page.find_element(By.CSS_SELECTOR, '#map .stop[data-stop="0"]').click()
    img = page.find_element(By.CSS_SELECTOR, "#detail img.obs")
    assert img.get_attribute("src").startswith("data:image/jpeg")
    assert page.execute_script("return arguments[0].complete && arguments[0].naturalWidth", img) > 0
    assert ref in page.find_element(By.CSS_SELECTOR, "#detail h3").text
    n_verdicts = len(info["verdicts_by_stop"].get(ref, []))
    assert (
        len(
            page.find_elements(By.CSS_SELECTOR, "#detail table")[0].find_elements(
                By.CSS_SELECTOR, "tbody tr"
            )
        )
        == n_verdicts
        > 0
    )
    n_dets = len(json.loads(Path(info["stops"][0]["detections_path"]).read_text()))
    assert len(page.find_elements(By.CSS_SELECTOR, "#detail .obs-wrap path.det")) == n_dets
    # $WORLDS_TEST_ARTIFACTS keeps the screenshot after pytest rotates its temp folders
    keep = os.environ.get("WORLDS_TEST_ARTIFACTS")
    shot = (Path(keep) if keep else run_report["base"]) / "report-stop0.png"
    shot.parent.mkdir(parents=True, exist_ok=True)
    page.save_screenshot(str(shot))
    assert shot.stat().st_size > 10_000
    print(f"screenshot: {shot}")


def test_browser_inspect_candidate_and_pan_zoom(page, run_report) -> None:
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By

    cand = page.find_element(By.CSS_SELECTOR, "#map .candidate")
    oid = cand.get_attribute("data-oid")
    page.execute_script(
        "arguments[0].dispatchEvent(new MouseEvent('click', {bubbles: true}))", cand
    )
    panel = page.find_element(By.ID, "detail").text
    assert oid in panel and "neighbours" in panel  # the SWS Inspect record
    svg = page.find_element(By.ID, "map")

    def view_box() -> list[float]:
        return [
            float(v)
            for v in page.execute_script(
                "return document.getElementById('map').getAttribute('viewBox')"
            ).split()
        ]

    before = view_box()
    page.find_element(By.ID, "zoom-in").click()
    zoomed = view_box()
    assert zoomed[2] < before[2]
    ActionChains(page).move_to_element(svg).click_and_hold().move_by_offset(
        120, 40
    ).release().perform()
    panned = view_box()
    assert panned[:2] != zoomed[:2] and panned[2] == zoomed[2]
    assert console_errors(page) == []


def test_report_unknown_run_is_a_clear_error(capsys) -> None:
    assert cli_main(["report", "no-such-run"]) == 2
    err = capsys.readouterr().err
    assert "no run 'no-such-run'" in err and "Traceback" not in err


def test_report_of_a_run_whose_map_changed_is_a_clear_error(run_report, capsys) -> None:
    """The report draws the prior the run's config names; a different map is refused, not drawn."""
    from worlds_flow.runfolder import RunFolder

    base = run_report["base"]
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_RUNS", str(base / "runs"))
        mp.setenv("WORLDS_CACHE", str(base / "cache"))
        run = RunFolder("report-demo")
        saved = run.manifest_path.read_bytes()
        try:
            run.update_manifest(prior_hash="0" * 64)
            assert cli_main(["report", "report-demo", "--out", str(base / "x.html")]) == 2
        finally:
            run.manifest_path.write_bytes(saved)
    err = capsys.readouterr().err
    assert "the map changed" in err and "fix:" in err and "Traceback" not in err
    assert not (base / "x.html").exists()
