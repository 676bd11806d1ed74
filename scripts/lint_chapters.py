"""Lint the chapters' code cells as the library's code is linted: `make lint` runs this.

    python scripts/lint_chapters.py [--fix] [chapters ...]

The code cells of each MyST-Markdown chapter are written, in order, to a Python file under
a temporary folder that mirrors the book's, and ruff checks and format-checks them with the
project's configuration. Besides ruff's rules, a chapter may not hold a bare ``assert``: a
check leaves a record (``hodolib.edition.verify``), or it is not a check. A cell's last
expression is what the cell shows, so ruff's "useless expression" is not an error here.

With ``--fix`` ruff's safe fixes and its formatting are applied to the cells in place
(through jupytext), and nothing else in the chapter changes.
"""

import argparse
import ast
import subprocess
import sys
import tempfile
from pathlib import Path

import jupytext

ROOT = Path(__file__).resolve().parents[1]
RUFF = Path(sys.executable).with_name("ruff")
IGNORE = "B018"  # a cell's last expression is its output


def code_of(path):
    """The chapter's code cells as one Python source, a ``# %%`` line before each."""
    nb = jupytext.read(path)
    cells = [c.source.rstrip() for c in nb.cells if c.cell_type == "code"]
    # two blank lines between cells: what ruff's format asks after a definition, and
    # allows after anything else at the top level
    return "\n\n\n".join(f"# %%\n{src}" for src in cells) + "\n"


def bare_asserts(source, name):
    """Line numbers of ``assert`` statements in the exported code."""
    return [
        f"{name}:{node.lineno}: a bare assert leaves no record; use hodolib.edition.verify"
        for node in ast.walk(ast.parse(source, filename=name))
        if isinstance(node, ast.Assert)
    ]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("chapters", nargs="*", type=Path)
    parser.add_argument("--fix", action="store_true", help="reformat the code cells in place")
    args = parser.parse_args(argv)
    chapters = args.chapters or sorted((ROOT / "book").glob("*/*.md"))
    chapters = [p.resolve() for p in chapters if "_build" not in p.parts]
    if args.fix:
        jupytext_cli = Path(sys.executable).with_name("jupytext")
        fixes = (
            f"{RUFF} check -q --fix-only --extend-ignore {IGNORE} {{}}",
            f"{RUFF} format -q {{}}",
        )
        for path in chapters:
            for fix in fixes:
                subprocess.run([jupytext_cli, "-q", "--pipe", fix, str(path)], check=True)
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        exported = []
        for path in chapters:
            rel = path.relative_to(ROOT).with_suffix(".py")
            out = Path(tmp) / rel
            out.parent.mkdir(parents=True, exist_ok=True)
            source = code_of(path)
            out.write_text(source)
            exported.append(out)
            problems += bare_asserts(source, str(rel))
        config = ["--config", str(ROOT / "pyproject.toml")]
        check = subprocess.run(
            [
                RUFF,
                "check",
                *config,
                "--extend-ignore",
                IGNORE,
                "--no-cache",
                "--output-format",
                "concise",
                *map(str, exported),
            ],
            capture_output=True,
            text=True,
            cwd=tmp,
        )
        fmt = subprocess.run(
            [RUFF, "format", *config, "--check", "--no-cache", *map(str, exported)],
            capture_output=True,
            text=True,
            cwd=tmp,
        )
    for result in (check, fmt):
        if result.returncode:
            problems.append(result.stdout.replace(tmp + "/", "").strip())
    if problems:
        print("\n".join(problems))
        print(
            "\n(the paths are the chapters' code cells exported to .py; "
            "`python scripts/lint_chapters.py --fix CHAPTER` reformats a chapter's cells)"
        )
        return 1
    print(f"{len(chapters)} chapters: code cells clean")
    return 0


if __name__ == "__main__":
    sys.exit(main())
