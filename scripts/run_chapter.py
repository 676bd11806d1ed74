"""Execute chapters outside the book and summarise their verification records.

    python scripts/run_chapter.py book/culp/02a-general-approach.md [more chapters]

Each chapter runs in a fresh kernel, as the book's build runs it. For each one this prints
its execution time, its records by layer, the smallest headroom of its checks and the
checks that state why their headroom is below ten; the first failing cell is printed
whole. The exit status is 1 if any chapter failed.
"""

import argparse
import re
import sys
import time
from collections import Counter
from pathlib import Path

import jupytext
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError

from hodolib.edition.execute import isolated_kernel
from hodolib.edition.verify import RECORD_MIME


def records(nb):
    """The verification records in an executed notebook's outputs, in order."""
    found = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            record = out.get("data", {}).get(RECORD_MIME)
            if record is not None:
                found.append(record)
    return found


def run(path, timeout):
    """Execute one chapter; return (seconds, records, error message or None)."""
    nb = jupytext.read(path)
    start = time.perf_counter()
    error = None
    with isolated_kernel() as kernel:
        client = NotebookClient(
            nb, km=kernel, timeout=timeout, resources={"metadata": {"path": path.parent}}
        )
        try:
            client.execute()
        except CellExecutionError as exc:
            # the traceback without its colours, from the cell's source on
            error = re.sub(r"\x1b\[[0-9;]*m", "", str(exc))
    return time.perf_counter() - start, records(nb), error


def summary(path, seconds, recs, error):
    layers = Counter(r["layer"] for r in recs)
    headrooms = [(r["headroom"], r["id"]) for r in recs if r.get("headroom") is not None]
    lines = [f"{path}: {seconds:.1f} s, {len(recs)} records ({dict(sorted(layers.items()))})"]
    if headrooms:
        h, item = min(headrooms)
        lines.append(f"  smallest headroom {h:.3g} ({item})")
    for r in recs:
        if r.get("headroom_reason"):
            lines.append(f"  low headroom {r['headroom']:.3g} in {r['id']}: {r['headroom_reason']}")
    if error:
        lines.append("  FAILED:\n" + error)
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("chapters", nargs="+", type=Path, help="MyST-Markdown chapter files")
    parser.add_argument("--timeout", type=int, default=300, help="seconds per cell")
    args = parser.parse_args(argv)
    failed = False
    for path in args.chapters:
        if not path.is_file():
            parser.error(f"no such chapter: {path}")
        seconds, recs, error = run(path.resolve(), args.timeout)
        print(summary(path, seconds, recs, error), flush=True)
        failed |= error is not None
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
