"""The `heuristic` agent backend: deterministic for a seed, offline, the embedded default.

Rules: `heuristic_interpret` (lexicon), `heuristic_ground` (Find/Inspect), `heuristic_ask`,
`heuristic_reasoner` (plan/update), `heuristic_examiner` (perception + image statistics),
`heuristic_judge` (weighted verdicts), and `geometry` for the deterministic spatial checks.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

from worlds_flow.agents.base import AgentBackend, AgentsConfig, Usage
from worlds_flow.agents.heuristic_examiner import HeuristicExaminer
from worlds_flow.agents.heuristic_judge import HeuristicJudge
from worlds_flow.agents.heuristic_reasoner import HeuristicReasoner

_RULE_MODULES = ("heuristic_interpret", "heuristic_ground", "heuristic_ask", "heuristic_reasoner",
                 "heuristic_examiner", "heuristic_judge", "evidence", "geometry")
# Packages whose every module is a rule module (the reading grammar, the grounding stages).
_RULE_PACKAGES = ("reading", "grounding")


def _rule_files() -> list[Path]:
    here = Path(__file__).parent
    files = [here / f"{m}.py" for m in _RULE_MODULES]
    for pkg in _RULE_PACKAGES:
        files.extend(sorted((here / pkg).glob("*.py")))
    return files


def rules_hash() -> str:
    """sha256 over the rule modules' source: the heuristic backend's 'model id' for provenance."""
    h = hashlib.sha256()
    for f in _rule_files():
        h.update(f.read_bytes())
    return h.hexdigest()[:16]


def make_heuristic_agents(cfg: AgentsConfig) -> AgentBackend:
    usage = Usage()
    rid = f"heuristic-rules@{rules_hash()}"
    return AgentBackend(
        reasoner=HeuristicReasoner(cfg, usage),
        examiner=HeuristicExaminer(usage),
        judge=HeuristicJudge(cfg, usage),
        name="heuristic",
        config=cfg,
        model_ids={"reasoner": rid, "examiner": rid, "judge": rid},
        prompt_hashes={},
        usage=usage,
    )
