"""The mutation test forks a mutant at each transcription and reads its verdict."""

import json
import os
import subprocess
import sys
import textwrap

from conftest import NOTEBOOK_HEADER

HEADER = NOTEBOOK_HEADER + "\n# One sound item, one hollow check and one check by proxy\n"

CELLS = [
    """\
import sympy as sp
from hodolib.edition import verify as V

x, y = sp.symbols("x y", positive=True)
""",
    # sound: the derivation is compared with the transcription
    """\
eq4 = V.transcribe("culp:eq:4", sp.Eq(y, 2 * x))
V.derive("culp:eq:4", sp.Eq(y, x + x), eq4, how="x + x = 2 x")
""",
    # hollow: the check compares a retyped number with itself
    """\
eq5 = V.transcribe("culp:eq:5", sp.Eq(y, 3 * x))
V.check("culp:eq:5", 3.0, 3.0, rtol=1e-12, against="the same number", kind="integration")
""",
    # by proxy: item 6's transcription is tested only under item 7
    """\
eq6 = V.transcribe("culp:eq:6", sp.Eq(y, 4 * x))
V.derive("culp:eq:7", sp.Eq(y, 2 * (x + x)), eq6, how="2 (x + x) = 4 x")
""",
]


def run_mutants(tmp_path, wanted):
    chapter = tmp_path / "chapter.md"
    chapter.write_text(
        HEADER + "".join(f"\n```{{code-cell}} ipython3\n{c}```\n" for c in CELLS),
        encoding="utf-8",
    )
    script = textwrap.dedent(
        f"""
        import json, pathlib
        from hodolib.edition.mutation import execute_chapter
        verdicts, error = execute_chapter(pathlib.Path({str(chapter)!r}), {wanted!r})
        print("VERDICTS", json.dumps([verdicts, error]))
        """
    )
    env = {**os.environ, "HODOLIB_FIGURE_DIR": str(tmp_path / "figures"), "MPLBACKEND": "Agg"}
    out = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, env=env, check=True
    ).stdout
    line = next(s for s in out.splitlines() if s.startswith("VERDICTS "))
    return json.loads(line.removeprefix("VERDICTS "))


def test_each_mutant_gets_its_own_verdict(tmp_path):
    verdicts, error = run_mutants(tmp_path, None)
    assert error is None
    outcomes = {v["item"]: v["outcome"] for v in verdicts}
    assert outcomes == {
        "culp:eq:4": "killed",
        "culp:eq:4@lhs": "killed",
        "culp:eq:5": "survived",
        "culp:eq:5@lhs": "survived",
        "culp:eq:6": "caught downstream",
        "culp:eq:6@lhs": "caught downstream",
    }
    proxy = next(v for v in verdicts if v["item"] == "culp:eq:6")
    assert proxy["detail"] == "first failure on culp:eq:7"


def test_a_sample_names_what_it_never_reached(tmp_path):
    verdicts, _ = run_mutants(tmp_path, ["culp:eq:5@lhs", "culp:eq:8"])
    assert [(v["item"], v["outcome"]) for v in verdicts] == [
        ("culp:eq:5@lhs", "survived"),
        ("culp:eq:8", "not reached"),
    ]
