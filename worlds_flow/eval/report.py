"""Benchmark report from results.jsonl: the paper's tables, paired counts, budgets and plots.

Tables (paper §IV-A shapes):
- main: arm, n, SR (%), OSR (%), SPL, median NE at the primary budget;
- K table: requested map objects, initial sensing stops, candidate coverage (%) per K arm;
- compute: model requests (median), input / generated tokens (mean, k), wall time per episode
  (median s) and worker minutes (sum);
- paired counts against the control: success only with the control, only with the arm, both,
  neither (same episode ids);
- budget study: SR at the short budget vs the primary one (the same recorded decisions);
- by target kind: SR per arm and kind; arrival error of completed sensing legs.
Plots (PNG, matplotlib Agg): SR by arm, the K sweep (SR and coverage vs K), success vs compute.
"""

from __future__ import annotations

import json
import statistics
from collections import defaultdict
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from worlds_flow.eval.metrics import EpisodeScore, aggregate
from worlds_flow.fileio import write_json

ARM_ORDER = ("control", "k1", "k2", "k4", "k8", "no_examiner", "commit_first", "nearest_match")
K_ARMS = {"k1": 1, "k2": 2, "k4": 4, "k8": 8}


def read_results(path: str | Path) -> list[dict[str, Any]]:
    """Rows of results.jsonl; the last row per (episode, arm) wins (a rerun supersedes)."""
    p = Path(path)
    if not p.is_file():
        return []
    rows: dict[tuple[str, str], dict[str, Any]] = {}
    for line in p.read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if not line:
            continue
        try:
            r = json.loads(line)
        except json.JSONDecodeError:
            continue  # a line cut by an interrupted write: its task simply runs again
        rows[(r["episode_id"], r["arm"])] = r
    return list(rows.values())


def _ok(rows: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    return [r for r in rows if r.get("status") == "done"]


def _arms(rows: Sequence[dict[str, Any]]) -> list[str]:
    present = {r["arm"] for r in rows}
    return [a for a in ARM_ORDER if a in present] + sorted(present - set(ARM_ORDER))


def _score(r: dict[str, Any], budget: int) -> EpisodeScore | None:
    s = r.get("scores", {}).get(str(budget))
    return EpisodeScore.model_validate(s) if s else None


def _median(xs: Sequence[float]) -> float:
    return statistics.median(xs) if xs else float("nan")


def _pct(flags: Sequence[bool | None]) -> float:
    """Percent true among the defined flags (NaN when none is defined)."""
    xs = [bool(f) for f in flags if f is not None]
    return 100.0 * sum(xs) / len(xs) if xs else float("nan")


def _mean(xs: Sequence[float]) -> float:
    return sum(xs) / len(xs) if xs else float("nan")


def summarise(
    rows: Sequence[dict[str, Any]], budgets: Sequence[int] = (200, 100)
) -> dict[str, Any]:
    """All report numbers as one JSON-able dict."""
    ok = _ok(rows)
    primary = budgets[0]
    by_arm: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in ok:
        by_arm[r["arm"]].append(r)
    arms = _arms(ok)
    out: dict[str, Any] = {
        "budgets": list(budgets),
        "arms": arms,
        "n_rows": len(rows),
        "n_errors": sum(r.get("status") != "done" for r in rows),
    }
    main = {}
    for a in arms:
        per_b = {}
        for b in budgets:
            scores = [s for r in by_arm[a] if (s := _score(r, b)) is not None]
            per_b[str(b)] = aggregate(scores).model_dump()
        rs = by_arm[a]
        main[a] = {
            **per_b[str(primary)],
            "by_budget": per_b,
            "no_commitment": sum(not r.get("committed") for r in rs),
            "coverage": 100.0 * _mean([float(bool(r.get("coverage"))) for r in rs]),
            # Object-level metrics, over episodes whose target is a map object id.
            "identity": _pct([r.get("identity") for r in rs]),
            "candidate_recall": _pct([r.get("candidate_recall") for r in rs]),
            "requested_objects": _mean([float(r.get("requested_objects", 0)) for r in rs]),
            "initial_stops": _mean([float(r.get("initial_stops", 0)) for r in rs]),
            "stops": _mean([float(r.get("stops", 0)) for r in rs]),
            "requests_median": _median([float(r.get("requests", 0)) for r in rs]),
            "input_tokens_mean_k": _mean([r.get("input_tokens", 0) / 1000 for r in rs]),
            "output_tokens_mean_k": _mean([r.get("output_tokens", 0) / 1000 for r in rs]),
            "wall_s_median": _median([float(r.get("wall_s", 0.0)) for r in rs]),
            "worker_min": sum(float(r.get("wall_s", 0.0)) for r in rs) / 60.0,
            "runtime_selected": sum(r.get("selected_provenance") == "runtime" for r in rs),
        }
        # Among episodes whose trajectory enters the target region, the share that finish there.
        pb = per_b[str(primary)]
        main[a]["finish_given_enter"] = 100.0 * pb["sr"] / pb["osr"] if pb["osr"] else float("nan")
    out["main"] = main
    # Paired counts against the control, on episode ids both arms finished.
    paired = {}
    if "control" in by_arm:
        ctrl = {r["episode_id"]: r for r in by_arm["control"]}
        for a in arms:
            if a == "control":
                continue
            other = {r["episode_id"]: r for r in by_arm[a]}
            common = sorted(set(ctrl) & set(other))
            cs = [_score(ctrl[e], primary) for e in common]
            xs = [_score(other[e], primary) for e in common]
            pairs = [(c.success, x.success) for c, x in zip(cs, xs, strict=True) if c and x]
            paired[a] = {
                "n": len(pairs),
                "only_control": sum(c and not x for c, x in pairs),
                "only_arm": sum(x and not c for c, x in pairs),
                "both": sum(c and x for c, x in pairs),
                "neither": sum(not c and not x for c, x in pairs),
                "sr_diff_pts": (
                    100.0 * (sum(c for c, _ in pairs) - sum(x for _, x in pairs)) / len(pairs)
                )
                if pairs
                else float("nan"),
            }
    out["paired_vs_control"] = paired
    kinds: dict[str, dict[str, Any]] = defaultdict(dict)
    for a in arms:
        groups: dict[str, list[EpisodeScore]] = defaultdict(list)
        for r in by_arm[a]:
            s = _score(r, primary)
            if s is not None:
                groups[str(r.get("target_kind"))].append(s)
        for k, ss in groups.items():
            agg = aggregate(ss)
            kinds[k][a] = {"n": agg.n, "sr": agg.sr}
    out["by_kind"] = dict(kinds)
    legs = [g for r in ok for g in r.get("sensing_leg_errors", [])]
    out["arrival"] = {
        "n_legs": len(legs),
        "median_m": _median([g[0] for g in legs]),
        "max_m": max((g[0] for g in legs), default=float("nan")),
        "max_altitude_m": max((g[1] for g in legs), default=float("nan")),
    }
    return out


def _fmt(v: float, nd: int = 1) -> str:
    return "–" if v != v else f"{v:.{nd}f}"  # NaN -> dash


def render_markdown(
    summary: dict[str, Any], *, title: str = "Benchmark", labels: dict[str, str] | None = None
) -> str:
    labels = labels or {}
    arms = summary["arms"]
    budgets = summary["budgets"]
    m = summary["main"]
    lines = [
        f"# {title}",
        "",
        f"Primary budget {budgets[0]} actions; {summary['n_rows']} rows, "
        f"{summary['n_errors']} errors. SR/OSR in %, SPL a fraction; positional metrics "
        "(20 m planar radius); identity (committed object == target object) and candidate "
        "recall (target among any Reasoner's candidates) in %, over episodes with a target id.",
        "",
        "## Results",
        "",
        "| Arm | n | SR | OSR | SPL | NE med (m) | finish / enter (%) | no commit "
        "| identity | cand. recall |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for a in arms:
        r = m[a]
        lines.append(
            f"| {labels.get(a, a)} | {r['n']} | {_fmt(r['sr'])} | {_fmt(r['osr'])} | "
            f"{r['spl']:.3f} | {_fmt(r['ne_median_m'])} | {_fmt(r['finish_given_enter'])} | "
            f"{r['no_commitment']} | {_fmt(r.get('identity', float('nan')))} "
            f"| {_fmt(r.get('candidate_recall', float('nan')))} |"
        )
    ks = [a for a in arms if a in K_ARMS]
    if ks:
        lines += [
            "",
            "## Candidate coverage and shared sensing (K arms)",
            "",
            "| K | Requested map objects | Sensing stops | Candidate coverage (%) | SR |",
            "|---:|---:|---:|---:|---:|",
        ]
        for a in ks:
            r = m[a]
            lines.append(
                f"| {K_ARMS[a]} | {r['requested_objects']:.2f} | {r['initial_stops']:.2f}"
                f" | {_fmt(r['coverage'])} | {_fmt(r['sr'])} |"
            )
    lines += [
        "",
        "## Success beside compute",
        "",
        "| Arm | SR | Model requests (median) | Input tokens (k, mean) | "
        "Generated tokens (k, mean) | Wall s / episode (median) | Worker min |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for a in arms:
        r = m[a]
        lines.append(
            f"| {labels.get(a, a)} | {_fmt(r['sr'])} | {_fmt(r['requests_median'], 0)} | "
            f"{_fmt(r['input_tokens_mean_k'], 2)} | {_fmt(r['output_tokens_mean_k'], 2)} "
            f"| {_fmt(r['wall_s_median'], 2)} | {_fmt(r['worker_min'], 2)} |"
        )
    if summary["paired_vs_control"]:
        lines += [
            "",
            "## Paired counts against the control (same episode ids)",
            "",
            "| Arm | n | only control | only arm | both | neither | SR diff (pts) |",
            "|---|---:|---:|---:|---:|---:|---:|",
        ]
        for a, p in summary["paired_vs_control"].items():
            lines.append(
                f"| {labels.get(a, a)} | {p['n']} | {p['only_control']} | {p['only_arm']}"
                f" | {p['both']} | {p['neither']} | {_fmt(p['sr_diff_pts'])} |"
            )
    if len(budgets) > 1:
        hdr = " | ".join(f"SR@{b}" for b in budgets)
        lines += [
            "",
            "## Movement budget (same recorded decisions replayed)",
            "",
            f"| Arm | {hdr} | diff (pts) |",
            "|---|" + "---:|" * (len(budgets) + 1),
        ]
        for a in arms:
            vals = [m[a]["by_budget"][str(b)]["sr"] for b in budgets]
            lines.append(
                f"| {labels.get(a, a)} | "
                + " | ".join(_fmt(v) for v in vals)
                + f" | {_fmt(vals[0] - vals[-1])} |"
            )
    if summary["by_kind"]:
        lines += [
            "",
            "## SR by target kind",
            "",
            "| Kind | " + " | ".join(arms) + " |",
            "|---|" + "---:|" * len(arms),
        ]
        for k, per in sorted(summary["by_kind"].items()):
            cells = [f"{_fmt(per[a]['sr'])} (n={per[a]['n']})" if a in per else "–" for a in arms]
            lines.append(f"| {k} | " + " | ".join(cells) + " |")
    ar = summary["arrival"]
    lines += [
        "",
        f"Completed sensing legs: {ar['n_legs']}, arrival error median "
        f"{_fmt(ar['median_m'], 2)} m, max {_fmt(ar['max_m'], 2)} m, max altitude error "
        f"{_fmt(ar['max_altitude_m'], 2)} m.",
        "",
    ]
    return "\n".join(lines)


def plot(
    summary: dict[str, Any], out_dir: str | Path, labels: dict[str, str] | None = None
) -> list[Path]:
    """SR by arm, K sweep, success vs compute (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = labels or {}
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    m = summary["main"]
    arms = summary["arms"]
    paths: list[Path] = []
    if not arms:
        return paths
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.bar([labels.get(a, a) for a in arms], [m[a]["sr"] for a in arms], color="#4477aa")
    ax.set_ylabel("SR (%)")
    ax.set_title(f"SR by arm (budget {summary['budgets'][0]})")
    ax.tick_params(axis="x", rotation=30)
    fig.tight_layout()
    paths.append(out / "sr_by_arm.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    ks = [a for a in arms if a in K_ARMS]
    if ks:
        fig, ax = plt.subplots(figsize=(5, 3.5))
        kx = [K_ARMS[a] for a in ks]
        ax.plot(kx, [m[a]["sr"] for a in ks], "o-", label="SR (%)")
        ax.plot(kx, [m[a]["coverage"] for a in ks], "s--", label="candidate coverage (%)")
        ax.set_xscale("log", base=2)
        ax.set_xticks(kx, [str(k) for k in kx])
        ax.set_xlabel("K (Reasoners launched and retained)")
        ax.legend()
        ax.set_title("K sweep")
        fig.tight_layout()
        paths.append(out / "k_sweep.png")
        fig.savefig(paths[-1], dpi=120)
        plt.close(fig)
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for a in arms:
        x = m[a]["requests_median"]
        ax.scatter([x], [m[a]["sr"]])
        ax.annotate(
            labels.get(a, a), (x, m[a]["sr"]), fontsize=7, xytext=(3, 3), textcoords="offset points"
        )
    ax.set_xlabel("model requests per episode (median)")
    ax.set_ylabel("SR (%)")
    ax.set_title("Success vs compute")
    fig.tight_layout()
    paths.append(out / "success_vs_compute.png")
    fig.savefig(paths[-1], dpi=120)
    plt.close(fig)
    return paths


def write_report(
    results_path: str | Path,
    out_dir: str | Path,
    *,
    budgets: Sequence[int] | None = None,
    title: str = "Benchmark",
    labels: dict[str, str] | None = None,
) -> dict[str, Any]:
    """Read results.jsonl, write report.md, report.json and the PNG plots; return the summary.
    Budgets default to those the rows were scored under, the largest (primary) first."""
    rows = read_results(results_path)
    if budgets is None:
        seen = {int(b) for r in _ok(rows) for b in r.get("scores", {})}
        budgets = sorted(seen, reverse=True) or [200]
    s = summarise(rows, budgets)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "report.md").write_text(render_markdown(s, title=title, labels=labels), encoding="utf-8")
    write_json(out / "report.json", s, indent=2)
    s["plots"] = [str(p) for p in plot(s, out, labels)]
    return s
