"""Figures of merit of the book build: `make bench`.

Builds a copy of the book in a temporary folder (the real build is left alone) and prints
the clean build time, the no-change rebuild time, the time to rebuild after one chapter's
code changed, and each chapter's execution time, against the project's targets.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml
from jupyter_cache import get_cache

ROOT = Path(__file__).resolve().parents[1]
JB = Path(sys.executable).with_name("jupyter-book")
TARGETS = {"no-change rebuild": 20.0, "chapter execution": 60.0}


def build(book, env):
    start = time.perf_counter()
    run = subprocess.run(
        [str(JB), "build", str(book), "-W", "-n", "--keep-going", "-q"],
        capture_output=True,
        text=True,
        env=env,
    )
    elapsed = time.perf_counter() - start
    if run.returncode != 0:
        sys.exit(f"build failed:\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}")
    return elapsed


def toc_chapters(book):
    """The chapter files of the table of contents, in book order."""
    toc = yaml.safe_load((book / "_toc.yml").read_text())
    files = []

    def walk(entries):
        for entry in entries:
            if "file" in entry:
                files.append(book / f"{entry['file']}.md")
            walk(entry.get("sections", []))

    for part in toc.get("parts", []):
        walk(part["chapters"])
    return files


def change_one_chapter(book):
    """Append a comment to the first code cell of the last chapter in the book that has one."""
    for chapter in reversed(toc_chapters(book)):
        text = chapter.read_text()
        marker = "```{code-cell} ipython3\n"
        if marker in text:
            head, tail = text.split(marker, 1)
            tail = tail.split("\n```", 1)
            chapter.write_text(f"{head}{marker}{tail[0]}\n# bench{chr(10)}```{tail[1]}")
            return chapter.relative_to(book)
    sys.exit("no chapter with a code cell")


def main():
    with tempfile.TemporaryDirectory() as tmp:
        book = Path(tmp) / "book"
        shutil.copytree(ROOT / "book", book, ignore=shutil.ignore_patterns("_build", "conf.py"))
        env = {**os.environ, "HODOLIB_FIGURE_DIR": str(Path(tmp) / "figures")}
        rows = [("clean build", build(book, env))]
        rows.append(("no-change rebuild", build(book, env)))
        changed = change_one_chapter(book)
        rows.append((f"one chapter changed ({changed})", build(book, env)))
        cache = get_cache(book / "_build" / ".jupyter_cache")
        chapters = sorted(
            (Path(r.uri).relative_to(book).as_posix(), r.data.get("execution_seconds", 0.0))
            for r in cache.list_cache_records()
        )
    width = max(len(name) for name, _ in rows + chapters) + 2
    failed = False
    print(f"{'build':{width}s} seconds")
    for name, seconds in rows:
        target = TARGETS.get(name)
        ok = target is None or seconds < target
        failed |= not ok
        note = "" if target is None else f"  (target < {target:g} s: {'ok' if ok else 'MISSED'})"
        print(f"{name:{width}s} {seconds:7.1f}{note}")
    print(f"\n{'chapter execution':{width}s} seconds  (target < 60 s each)")
    for name, seconds in chapters:
        ok = seconds < TARGETS["chapter execution"]
        failed |= not ok
        print(f"{name:{width}s} {seconds:7.1f}{'' if ok else '  MISSED'}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
