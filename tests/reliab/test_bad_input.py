"""Bad input over every command (issue 12 items 3, 4, 6, 9): each case runs the console script
the way a user does and must end with exit code 2, an ``error: <where>: <what>`` line with a
``fix:`` line, and no traceback. Cases run concurrently (a few subprocesses at once) and are
asserted one test per case; none of them runs a mission, so nothing here needs a full run.

Before these fixes: alias bombs hung for seconds to forever, a self-alias raised RecursionError,
start.lat=95 reached outputs as Infinity, a far start "succeeded", --start inf wrote a plan with an
Infinity home, --gsd nan / observe alt 0 / scene --seed -1 / a date-typed name / a bad --set value
were tracebacks, a run id with a trailing newline was accepted, a huge image was decoded.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
import yaml

from tests.reliab.support import FAST, Ran, assert_what_where_fix, worlds

BOMB = 'a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]\n' + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [" + ",".join([f"*{chr(97 + i)}"] * 9) + "]\n"
    for i in range(9)
)


def _mission(**changes: object) -> dict:
    doc = yaml.safe_load(FAST.read_text())
    for dotted, v in changes.items():
        node = doc
        *head, last = dotted.split("__")
        for k in head:
            node = node.setdefault(k, {})
        node[last] = v
    return doc


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    import cv2
    import numpy as np

    d = tmp_path_factory.mktemp("bad-input")
    f: dict[str, Path] = {}

    def put(name: str, text: str) -> None:
        f[name] = d / name
        f[name].write_text(text, encoding="utf-8")

    put("bomb_mission.yaml", BOMB + yaml.safe_dump(_mission()))
    put("self_alias.yaml", "mission: &m\n  name: x\n  loop: *m\n")
    put("deep.yaml", "mission: " + "[" * 200 + "]" * 200 + "\n")
    put("lat95.yaml", yaml.safe_dump(_mission(mission__start={"lat": 95.0, "lon": 24.9})))
    put("latinf.yaml", yaml.safe_dump(_mission()).replace("lat: 60.169906", "lat: .inf"))
    put("sydney.yaml", yaml.safe_dump(_mission(mission__start={"lat": -33.86, "lon": 151.21})))
    put("blank.yaml", yaml.safe_dump(_mission(mission__instruction="   \n ")))
    put("datename.yaml", yaml.safe_dump(_mission()).replace(
        "name: helsinki-station-parking", "name: 2024-01-01"))
    put("apikey.yaml", yaml.safe_dump(_mission(agents__api_key_env="AWS_SECRET_ACCESS_KEY")))
    put("bbox.yaml", yaml.safe_dump(_mission(mission__bbox=[24.95, 60.17, 24.94, 60.16])))
    put("unknown.yaml", yaml.safe_dump(_mission(flow__reasonerz=3)))
    (d / "latin1.yaml").write_bytes("mission:\n  name: caf\xe9\n".encode("latin-1"))
    f["latin1.yaml"] = d / "latin1.yaml"
    put("req.json", '[{"object_id": "osm:way/27558514", "question": "is there a car?"}]')
    put("episodes_bomb.yaml", BOMB)
    put("contract_bomb.yaml", "contract:\n" + "".join(
        "  " + ln + "\n" for ln in BOMB.splitlines()))
    # A 12000 x 12000 PNG: 160 kB on disk, 432 MB decoded.
    f["huge.png"] = d / "huge.png"
    cv2.imwrite(str(f["huge.png"]), np.zeros((12000, 12000), np.uint8))
    f["small.png"] = d / "small.png"
    cv2.imwrite(str(f["small.png"]), np.full((64, 64, 3), 120, np.uint8))
    f["dir"] = d
    return f


def cases(f: dict[str, Path]) -> dict[str, tuple[list[str], tuple[str, ...]]]:
    m = str(FAST)
    missing = str(f["dir"] / "no" / "such" / "dir")
    return {
        # --- YAML bounds (item 4): every YAML reader goes through yaml_io
        "mission alias bomb": (["run", str(f["bomb_mission.yaml"])], ("alias bomb",)),
        "self-referencing alias": (["run", str(f["self_alias.yaml"])], ("self-referencing",)),
        "deep nesting": (["run", str(f["deep.yaml"])], ("nesting deeper",)),
        "episode file alias bomb": (["eval", "episodes", "show", str(f["episodes_bomb.yaml"])],
                                    ("alias",)),
        "contract alias bomb": (["tour", "plan", "demo", str(f["req.json"]), "--contract",
                                 str(f["contract_bomb.yaml"])], ("alias",)),
        "--set alias bomb": (["run", m, "--set", "flow.seed=" + BOMB.replace("\n", " ")],
                             ("--set",)),
        # --- geography and non-finite values (item 6)
        "start.lat=95": (["run", str(f["lat95.yaml"])], ("mission.start.lat", "90")),
        "start.lat=.inf": (["run", str(f["latinf.yaml"])], ("finite",)),
        "start in Sydney on the Helsinki map": (["run", str(f["sydney.yaml"]), "--run-id", "syd"],
                                                ("outside the map", "mission.start")),
        "inverted bbox": (["run", str(f["bbox.yaml"])], ("bbox",)),
        "tour --start inf": (["tour", "plan", "demo", str(f["req.json"]), "--start",
                              "inf,0,50", "--plan", str(f["dir"] / "x.plan")], ("--start",)),
        "tour --time-limit nan": (["tour", "plan", "demo", str(f["req.json"]), "--time-limit",
                                   "nan"], ("--time-limit",)),
        # --- smaller input errors (item 9)
        "run id with a trailing newline": (["run", m, "--run-id", "abc\n"], ("--run-id",)),
        "run id with a slash": (["run", m, "--run-id", "../x"], ("--run-id",)),
        "whitespace-only instruction": (["run", str(f["blank.yaml"])], ("instruction", "blank")),
        "date-typed name": (["run", str(f["datename.yaml"])], ("mission.name", "date", "quote")),
        "unparsable --set value": (["run", m, "--set", "flow.seed=[1"], ("--set flow.seed",)),
        "llm backend without a model (no orphan run)": (
            ["run", m, "--set", "agents.backend=llm", "--run-id", "orphan"], ("agents.model",)),
        "api_key_env not a key": (["run", str(f["apikey.yaml"])], ("api_key_env",)),
        "unknown key": (["run", str(f["unknown.yaml"])], ("unknown key", "reasonerz")),
        "missing mission file": (["run", str(f["dir"] / "nope.yaml")], ("not found",)),
        "mission file not UTF-8": (["run", str(f["latin1.yaml"])], ("utf-8",)),
        "--plan into a missing folder": (["tour", "plan", "demo", str(f["req.json"]), "--plan",
                                          missing + "/x.plan"], ("does not exist",)),
        "observe --at x,y,0": (["observe", str(f["dir"] / "s.geojson"), str(f["dir"] / "v.png"),
                                "--at", "0,0,0"], ("--at", "above ground")),
        "segment --gsd nan": (["segment", str(f["small.png"]), "-c", "car", "--gsd", "nan"],
                              ("--gsd",)),
        "segment --gsd -1": (["segment", str(f["small.png"]), "-c", "car", "--gsd", "-1"],
                             ("--gsd",)),
        "segment a decompression bomb": (["segment", str(f["huge.png"]), "-c", "car"],
                                         ("mp cap",)),
        "segment overlay into a missing folder": (["segment", str(f["small.png"]), "-c", "car",
                                                   "--overlay", missing + "/o.png"],
                                                  ("--overlay", "does not exist")),
        "segment missing image": (["segment", str(f["dir"] / "none.png"), "-c", "car"],
                                  ("no such image",)),
        "scene make --seed -1": (["scene", "make", "demo", str(f["dir"] / "s.geojson"),
                                  "--seed", "-1"], ("--seed",)),
        # --- run commands on ids / folders that are not there
        "resume unknown id": (["resume", "nope"], ("no run",)),
        "inspect unknown id": (["inspect", "nope"], ("no run",)),
        "fork unknown id": (["fork", "nope", "--checkpoint", "x"], ("no run",)),
        "eval score unknown id": (["eval", "score", "nope"], ("no run",)),
        "runs prune without a rule": (["runs", "prune"], ("nothing to prune",)),
        "runs prune --older-than 7x": (["runs", "prune", "--older-than", "7x"],
                                       ("--older-than",)),
        "runs unlock bad id": (["runs", "unlock", "a b"], ("run id",)),
        "sws stats missing map": (["sws", "stats", str(f["dir"] / "none.osm.pbf")], ("none",)),
    }


@pytest.fixture(scope="module")
def ran(files: dict[str, Path]) -> dict[str, Ran]:
    table = cases(files)
    with ThreadPoolExecutor(max_workers=3) as pool:
        futures = {name: pool.submit(worlds, *args) for name, (args, _) in table.items()}
        return {name: fut.result() for name, fut in futures.items()}


CASE_NAMES = list(cases({k: Path("/x") for k in ("dir", "req.json", "small.png", "huge.png")}
                        | {n: Path("/x") for n in (
                            "bomb_mission.yaml", "self_alias.yaml", "deep.yaml",
                            "lat95.yaml", "latinf.yaml", "sydney.yaml", "blank.yaml",
                            "datename.yaml", "apikey.yaml", "bbox.yaml", "unknown.yaml",
                            "latin1.yaml", "episodes_bomb.yaml", "contract_bomb.yaml")}))


@pytest.mark.parametrize("name", CASE_NAMES)
def test_bad_input_is_a_clear_error(name: str, ran: dict[str, Ran], files: dict[str, Path]):
    _, needles = cases(files)[name]
    assert_what_where_fix(ran[name], *needles)


def test_no_output_claimed_or_left_behind(ran: dict[str, Ran], files: dict[str, Path]) -> None:
    d = files["dir"]
    assert not (d / "x.plan").exists()  # --start inf wrote a plan with an Infinity home before
    assert not (d / "no").exists()  # a missing output folder is not created
    assert "overlay" not in ran["segment overlay into a missing folder"].out
    assert not list(Path(d).glob("*.overlay.png"))
    runs = Path(__import__("os").environ["WORLDS_RUNS"])
    assert not (runs / "syd").exists()  # config errors leave no orphan run folder
    assert not (runs / "orphan").exists()
