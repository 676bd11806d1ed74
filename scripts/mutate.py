"""The mutation test of the ledger: a misprinted transcription must fail its own item.

    python scripts/mutate.py [--per-chapter N | --all] [--seed S | --seed-from-commit]
                             [--items ID ...] [CHAPTER ...]

For each sampled item, the chapter that transcribes it is executed once with that item's
printed form perturbed (``hodolib.edition.verify.mutant``: one side scaled by 8/7, the
right or, for ``ID@lhs``, the left), as if the report had printed it so. The item's own
derivation or check must then fail, and the failure must name that item: a mutant that
survives, or that is caught only by some later item, shows a layer that does not test what
its name says. The items and sides are drawn anew on each run (the seed is printed, so that
a run can be repeated), or from the commit checked out (``--seed-from-commit``:
each commit draws its own sample, and the same sample every time it is tested). The share
of mutants killed and every survivor are printed and written to
``book/_build/mutation.json``. The exit status is 1 if any mutant survived.
"""

import argparse
import json
import os
import random
import re
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from run_chapter import run

from hodolib.edition.execute import toc_chapters
from hodolib.edition.verify import MUTATE_ENV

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


def attempt(chapter, item, timeout):
    """Execute the chapter with one item mutated; (chapter, item, outcome, detail)."""
    os.environ[MUTATE_ENV] = item
    seconds, _, error = run(chapter, timeout)
    if error is None:
        return chapter, item, "survived", f"the chapter ran clean in {seconds:.0f} s"
    failing = re.findall(r"VerificationError: ([a-z]+:[a-z]+:[^:\s]+):", error)
    if failing and failing[-1] == item.partition("@")[0]:
        return chapter, item, "killed", "its own layer failed"
    if failing:
        return chapter, item, "caught downstream", f"first failure on {failing[-1]}"
    return chapter, item, "caught downstream", "the chapter failed outside a verification layer"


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
        items = transcribed_items(chapter)
        if args.items:
            # an id, or id@lhs for the left side of an equation
            items = [t for t in args.items if t.partition("@")[0] in items]
        elif args.all:
            items = [f"{i}{side}" for i in items for side in ("", "@lhs")]
        else:
            items = [
                f"{i}{rng.choice(('', '@lhs'))}"
                for i in rng.sample(items, min(args.per_chapter, len(items)))
            ]
        work += [(chapter, item) for item in items]
    print(f"seed {seed}: {len(work)} mutants in {len(chapters)} chapters", flush=True)
    results = []
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(attempt, c, i, args.timeout) for c, i in work]
        for future in futures:
            chapter, item, outcome, detail = future.result()
            results.append(
                {
                    "chapter": chapter.relative_to(ROOT).as_posix(),
                    "item": item,
                    "outcome": outcome,
                    "detail": detail,
                }
            )
            print(f"  {item}: {outcome} ({detail})", flush=True)
    killed = sum(r["outcome"] == "killed" for r in results)
    print(f"{killed} of {len(results)} mutants killed by their own item")
    for r in results:
        if r["outcome"] != "killed":
            print(f"  not killed: {r['item']} in {r['chapter']}: {r['outcome']}, {r['detail']}")
    out = ROOT / "book" / "_build" / "mutation.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"seed": seed, "results": results}, indent=1) + "\n")
    return 0 if killed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
