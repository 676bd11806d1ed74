"""Execute the book's chapters in parallel into MyST-NB's execution cache.

    python -m hodolib.edition.execute book [--jobs N] [--timeout S]

Sphinx reads the chapters one after another, and MyST-NB executes each chapter that is
not in its jupyter-cache as it reads it, so a clean build runs every chapter on one core.
This command runs first: it reads each chapter of the table of contents exactly as MyST-NB
does (so that the cache's hash of its code cells is the one MyST-NB will look up), executes
those the cache does not hold on ``N`` worker processes, longest first, and stores the
executed notebooks in the cache from this process alone (the cache is an SQLite database).
Sphinx then finds every chapter in the cache and only renders.

A chapter that fails is not cached; its failing cell is printed and the command exits
with status 1 after the others have run, so that every failure of a build is reported at
once.

With ``--cache`` and ``--ledger`` the chapters run into a cache of their own and their
records are joined into a ledger without Sphinx: that is how the book is executed a second
time under another numeric environment (``make second-env``).
"""

import argparse
import contextlib
import json
import os
import re
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import yaml

from hodolib.edition.ledger import write_ledger

#: Where MyST-NB keeps its cache, relative to the book (Jupyter Book's default).
CACHE = Path("_build") / ".jupyter_cache"

#: Each chapter's last execution time, kept beside the cache (not in it, so that it survives
#: the cache being emptied by a change to the library): the next build starts the longest
#: chapters first.
TIMES = "execution-times.json"


def toc_chapters(book):
    """The source files of the table of contents that are notebooks, in book order."""
    toc = yaml.safe_load((book / "_toc.yml").read_text())
    files = []

    def walk(node):
        if isinstance(node, dict):
            if "file" in node:
                files.append(node["file"])
            for value in node.values():
                walk(value)
        elif isinstance(node, list):
            for value in node:
                walk(value)

    walk(toc)
    paths = [book / (f if f.endswith(".md") else f + ".md") for f in files]
    return [p for p in paths if p.exists() and _is_notebook(p)]


def _is_notebook(path):
    from myst_nb.core.read import is_myst_markdown_notebook

    return is_myst_markdown_notebook(path.read_text(encoding="utf-8"))


def read_chapter(path):
    """The chapter as MyST-NB reads it for Sphinx."""
    from myst_nb.core.read import read_myst_markdown_notebook
    from myst_parser.config.main import MdParserConfig

    return read_myst_markdown_notebook(
        path.read_text(encoding="utf-8"),
        config=MdParserConfig(),
        add_source_map=True,
        path=str(path),
    )


@contextlib.contextmanager
def isolated_kernel():
    """A Python kernel's manager on Unix sockets in a folder of its own, stopped on exit.

    Kernels started at the same moment on TCP can draw the same free port (each probes one
    and releases it before the kernel binds it), and one of them then dies before it
    replies. Sockets in a folder of the kernel's own cannot collide.
    """
    from jupyter_client.manager import KernelManager

    with tempfile.TemporaryDirectory(prefix="hodolib-kernel-") as sockets:
        kernel = KernelManager(
            kernel_name="python3", transport="ipc", ip=os.path.join(sockets, "kernel")
        )
        try:
            yield kernel
        finally:
            # a kernel handed to an executor is the caller's to stop
            if kernel.has_kernel:
                kernel.shutdown_kernel(now=True)


def _execute(path, timeout):
    """Worker: execute one chapter; (path, notebook or None, seconds, error text)."""
    from jupyter_cache.executors.utils import single_nb_execution

    nb = read_chapter(path)
    with isolated_kernel() as kernel:
        result = single_nb_execution(
            nb,
            cwd=str(path.parent),
            timeout=timeout,
            allow_errors=False,
            meta_override=True,
            km=kernel,
        )
    if result.err is not None:
        return path, None, result.time, re.sub(r"\x1b\[[0-9;]*m", "", result.exc_string)
    return path, nb, result.time, None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("book", type=Path, help="the book's folder (holding _toc.yml)")
    parser.add_argument(
        "--jobs", type=int, default=os.cpu_count() or 1, help="worker processes (all cores)"
    )
    parser.add_argument(
        "--timeout", type=int, help="seconds per cell (default: execute.timeout of _config.yml)"
    )
    parser.add_argument(
        "--cache", type=Path, help=f"the jupyter-cache folder (default BOOK/{CACHE.as_posix()})"
    )
    parser.add_argument(
        "--ledger", type=Path, help="also write the ledger of the executed chapters here"
    )
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1; got {args.jobs}")

    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    book = args.book.resolve()
    if not (book / "_toc.yml").is_file():
        parser.error(f"{args.book} holds no _toc.yml: give the book's folder")
    if args.timeout is None:
        config = yaml.safe_load((book / "_config.yml").read_text()) or {}
        args.timeout = int((config.get("execute") or {}).get("timeout", 300))
    cache_dir = args.cache.resolve() if args.cache else book / CACHE
    cache = get_cache(str(cache_dir))
    chapters = toc_chapters(book)
    todo, previous = [], {}
    for path in chapters:
        try:
            cache.match_cache_notebook(read_chapter(path))
        except KeyError:
            todo.append(path)
    # Longest first, from the times of earlier executions of each chapter: the two cores
    # then finish together instead of one waiting for a long chapter started last.
    times_file = cache_dir.parent / TIMES
    if times_file.exists():
        previous.update(json.loads(times_file.read_text(encoding="utf-8")))
    for record in cache.list_cache_records():
        if Path(record.uri).is_relative_to(book):
            name = Path(record.uri).relative_to(book).as_posix()
            previous[name] = record.data.get("execution_seconds", 0.0)
    todo.sort(key=lambda p: -previous.get(p.relative_to(book).as_posix(), 60.0))
    print(
        f"{len(chapters) - len(todo)} of {len(chapters)} chapters cached; executing "
        f"{len(todo)} on {min(args.jobs, max(len(todo), 1))} processes",
        flush=True,
    )
    failures, start = [], time.perf_counter()
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(_execute, p, args.timeout) for p in todo]
        for k, future in enumerate(as_completed(futures), 1):
            path, nb, seconds, error = future.result()
            name = path.relative_to(book).as_posix()
            if error is None:
                # MyST-NB stages a chapter under its path as a string: the same uri here
                cache.cache_notebook_bundle(
                    CacheBundleIn(nb, str(path), data={"execution_seconds": seconds}),
                    check_validity=False,
                    overwrite=True,
                )
                previous[name] = seconds
                print(f"[{k}/{len(todo)}] {name}: {seconds:.1f} s", flush=True)
            else:
                failures.append((name, error))
                print(f"[{k}/{len(todo)}] {name}: FAILED after {seconds:.1f} s", flush=True)
    print(f"executed in {time.perf_counter() - start:.1f} s", flush=True)
    times_file.parent.mkdir(parents=True, exist_ok=True)
    times_file.write_text(json.dumps(previous, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    for name, error in failures:
        print(f"\n===== {name} failed =====\n{error}", file=sys.stderr)
    if failures:
        return 1
    if args.ledger:
        write_ledger(chapter_ledger(cache, book, chapters), args.ledger)
        print(f"ledger written to {args.ledger}")
    return 0


def chapter_ledger(cache, book, chapters):
    """The ledger of the chapters' records, read from their executed notebooks in the cache."""
    from hodolib.edition.ledger import build_ledger
    from hodolib.edition.verify import RECORD_MIME

    records = {}
    for path in chapters:
        _, nb = cache.merge_match_into_notebook(read_chapter(path))
        records[path.relative_to(book).with_suffix("").as_posix()] = [
            out["data"][RECORD_MIME]
            for cell in nb.cells
            for out in cell.get("outputs", [])
            if RECORD_MIME in out.get("data", {})
        ]
    return build_ledger(records)


if __name__ == "__main__":
    sys.exit(main())
