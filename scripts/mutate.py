"""The mutation test of the ledger: a misprinted transcription must fail its own item.

    python scripts/mutate.py [--per-chapter N | --all] [--seed S | --seed-from-commit]
                             [--items ID ...] [CHAPTER ...]

Each sampled item of a chapter is perturbed in its printed form
(``hodolib.edition.verify.mutant``: one side scaled by 8/7, the right or, for ``ID@lhs``,
the left), as if the report had printed it so. The item's own derivation or check must
then fail, and the failure must name that item: a mutant that survives, or that is caught
only by some later item, shows a layer that does not test what its name says. Each chapter
is executed once, and a mutant is forked at its item's transcription
(``hodolib.edition.mutation``), so that a chapter's mutants cost little more than the
chapter. The items and sides are drawn anew on each run (the seed is printed, so that a
run can be repeated), or from the commit checked out (``--seed-from-commit``: each commit
draws its own sample, and the same sample every time it is tested); ``--all`` takes both
sides of every item a chapter transcribes. The share of mutants killed and every survivor
are printed and written to ``book/_build/mutation.json``. The exit status is 1 if any
mutant survived or any chapter failed as printed.
"""

import os

# A mutant is forked from a running chapter: no numeric library may hold worker threads
# across the fork. Set before numpy is imported by anything below.
for _threads in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_threads] = "1"

import argparse  # noqa: E402
import json  # noqa: E402
import multiprocessing  # noqa: E402
import random  # noqa: E402
import re  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from concurrent.futures import ProcessPoolExecutor  # noqa: E402
from pathlib import Path  # noqa: E402

from hodolib.edition.execute import toc_chapters  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
TRANSCRIBED = re.compile(r"""V\.transcribe\(\s*["']([a-z]+:[a-z]+:[^"']+)["']""")


LEDGER = ROOT / "book" / "_build" / "ledger.json"


def transcribed_items(chapter):
    """The items a chapter transcribes (equations, and the formulas of captions, claims and
    decks), in order, without repeats: those named in a ``V.transcribe("id"`` call, and,
    once the book has been built, those the ledger shows transcribed in the chapter (ids
    formed in a loop, such as a table's rows)."""
    named = TRANSCRIBED.findall(chapter.read_text(encoding="utf-8"))
    if LEDGER.exists():
        doc = chapter.resolve().relative_to(ROOT / "book").with_suffix("").as_posix()
        named += [
            item["id"]
            for item in json.loads(LEDGER.read_text(encoding="utf-8"))["items"]
            if item["chapter"] == doc and item["layers"].get("transcribed")
        ]
    return list(dict.fromkeys(named))


def mutate_chapter(chapter, wanted, timeout):
    """Worker: execute one chapter with its mutants; (verdicts, error of the chapter)."""
    from hodolib.edition.mutation import execute_chapter

    # progress to this terminal; the chapter's own output is not wanted here
    out = os.fdopen(os.dup(1), "w", buffering=1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    name = chapter.relative_to(ROOT).as_posix()

    def progress(v):
        print(f"  {v['item']}: {v['outcome']} ({v['detail']}; {v['seconds']} s)", file=out)

    with tempfile.TemporaryDirectory(prefix="hodolib-mutants-") as figures:
        # the book's figures stay as built; panels kept beside the figures stay in here too
        os.environ["HODOLIB_FIGURE_DIR"] = os.path.join(figures, "figures")
        os.environ["MPLBACKEND"] = "Agg"
        start = time.perf_counter()
        verdicts, error = execute_chapter(chapter, wanted, timeout=timeout, progress=progress)
    print(f"{name}: {len(verdicts)} mutants in {time.perf_counter() - start:.0f} s", file=out)
    return verdicts, error


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("chapters", nargs="*", type=Path)
    parser.add_argument("--per-chapter", type=int, default=1, help="items drawn per chapter")
    parser.add_argument("--all", action="store_true", help="every transcribed item")
    parser.add_argument("--items", nargs="+", help="these items only")
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument(
        "--seed-from-commit", action="store_true", help="seed from the commit checked out"
    )
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--timeout", type=int, default=300)
    args = parser.parse_args(argv)
    if args.seed_from_commit:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True
        )
        args.seed = int(head.stdout.strip()[:8], 16)
    seed = args.seed if args.seed is not None else time.time_ns() % 2**32
    rng = random.Random(seed)
    chapters = [p.resolve() for p in args.chapters] or toc_chapters(ROOT / "book")
    work = []
    for chapter in chapters:
        if args.all:
            work.append((chapter, None))  # both sides of every item, found as it runs
            continue
        items = transcribed_items(chapter)
        if args.items:
            # an id, or id@lhs for the left side of an equation
            wanted = [t for t in args.items if t.partition("@")[0] in items]
        else:
            wanted = [
                f"{i}{rng.choice(('', '@lhs'))}"
                for i in rng.sample(items, min(args.per_chapter, len(items)))
            ]
        if wanted:
            work.append((chapter, wanted))
    print(f"seed {seed}: {len(work)} chapters", flush=True)
    results, broken = [], []
    # a fresh interpreter for each chapter, as a fresh kernel would be
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(args.jobs, mp_context=context, max_tasks_per_child=1) as pool:
        futures = [(c, pool.submit(mutate_chapter, c, w, args.timeout)) for c, w in work]
        for chapter, future in futures:
            verdicts, error = future.result()
            name = chapter.relative_to(ROOT).as_posix()
            if error is not None:
                broken.append(name)
                print(f"{name} failed as printed: {error}", flush=True)
            results += [{"chapter": name, **v} for v in verdicts]
    killed = sum(r["outcome"] == "killed" for r in results)
    print(f"{killed} of {len(results)} mutants killed by their own item")
    for r in results:
        if r["outcome"] != "killed":
            print(f"  not killed: {r['item']} in {r['chapter']}: {r['outcome']}, {r['detail']}")
    out = ROOT / "book" / "_build" / "mutation.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"seed": seed, "results": results}, indent=1) + "\n")
    for name in broken:
        print(f"  failed as printed: {name}")
    return 0 if killed == len(results) and not broken else 1


if __name__ == "__main__":
    sys.exit(main())
