"""`worlds eval report RESULTS --html`: report.md's tables and plots on one page, with a link to
each flow episode's run report; loaded in headless chromium and the link followed."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from tests.report.browser import chromium_or_skip, console_errors, headless_chromium
from worlds_flow.cli import main as cli_main
from worlds_flow.eval.episodes import EpisodeSet, save_episode_set
from worlds_flow.eval.generator import Episode
from worlds_flow.records import Pose

EPISODE = Episode(
    episode_id="tinyhtml/0",
    instruction="a red car parked near Kiasma",
    map="demo",
    scene_seed=1,
    start=Pose(x=-100.0, y=50.0, z=50.0, yaw_deg=90.0),
    target_xy=(-150.0, 180.0),
    target_kind="vehicle",
)


@pytest.fixture(scope="module")
def bench(tmp_path_factory: pytest.TempPathFactory):
    """One episode under the control arm (a flow run) and the nearest-match baseline."""
    from worlds_flow.eval.report import read_results

    base = tmp_path_factory.mktemp("bench-html")
    save_episode_set(
        EpisodeSet(name="tinyhtml", map="demo", episodes=(EPISODE,)), base / "tinyhtml.json"
    )
    doc = {
        "name": "tinyhtml",
        "episodes": ["tinyhtml.json"],
        "arms": ["control", "nearest_match"],
        "budgets": [200, 100],
        "out": str(base / "out"),
        "mission": {"flow": {"seed": 0}},
    }
    (base / "bench.yaml").write_text(yaml.safe_dump(doc))
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_CACHE", str(base / "cache"))
        # the benchmark command writes the HTML report itself with --html
        assert cli_main(["bench", "run", str(base / "bench.yaml"), "-q", "--html"]) == 0
        out = base / "out"
        assert (out / "report.html").is_file()
        assert all(r["status"] == "done" for r in read_results(out / "results.jsonl"))
        # and `eval report --html` rebuilds it from results.jsonl alone
        (out / "report.html").unlink()
        assert cli_main(["eval", "report", str(out / "results.jsonl"), "--html"]) == 0
    return {"results": out / "results.jsonl", "out": out}


def _data(page: Path) -> dict:
    text = page.read_text(encoding="utf-8")
    m = re.search(r'<script id="bench-data" type="application/json">(.*?)</script>', text, re.S)
    return json.loads(m[1])


def test_bench_html_holds_the_markdown_tables_and_links(bench) -> None:
    page = bench["out"] / "report.html"
    data = _data(page)
    md = (bench["out"] / "report.md").read_text(encoding="utf-8")
    tables = [b for b in data["blocks"] if b["kind"] == "table"]
    assert len(tables) == md.count("\n|---") and tables[0]["header"][0] == "Arm"
    assert {r[0] for r in tables[0]["rows"]} >= {"nearest-match", "control"} or len(
        tables[0]["rows"]
    ) == 2
    assert len(data["plots"]) >= 2 and all(
        p["src"].startswith("data:image/png") for p in data["plots"]
    )
    rows = {e["arm"]: e for e in data["episodes"]}
    assert rows["control"]["link"] == f"runs/{rows['control']['run_id']}/report.html"
    assert (bench["out"] / rows["control"]["link"]).is_file()
    assert rows["nearest_match"]["link"] is None and "baseline" in rows["nearest_match"]["note"]


def test_bench_html_in_chromium_links_to_the_run_report(bench) -> None:
    chromium_or_skip()  # before importing selenium, so a machine without it skips with the reason
    from selenium.webdriver.common.by import By

    with headless_chromium() as d:
        d.get((bench["out"] / "report.html").resolve().as_uri())
        assert console_errors(d) == []
        n_md_tables = (bench["out"] / "report.md").read_text().count("\n|---")
        assert len(d.find_elements(By.CSS_SELECTOR, "#tables table")) == n_md_tables
        assert len(d.find_elements(By.CSS_SELECTOR, "#plots img.plot")) >= 2
        assert len(d.find_elements(By.CSS_SELECTOR, "#episodes tbody tr")) == 2
        links = d.find_elements(By.CSS_SELECTOR, "#episodes a.run-link")
        assert len(links) == 1
        links[0].click()
        assert d.current_url.endswith("/report.html") and "/runs/" in d.current_url
        assert d.find_elements(By.CSS_SELECTOR, "#map .stop")
        assert console_errors(d) == []
