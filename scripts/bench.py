"""Figures of merit: `make bench`.

Builds a copy of the book in a temporary folder (the real build is left alone) and prints
the clean build time, the no-change rebuild time, the time to rebuild after one chapter's
code changed, each chapter's execution time, and the time the Culp Fig. 16-20 family took
inside its chapter, against the project's targets; then times the propagation of 10^6
relative states with the library against a plain-Python loop over the same states, the
integration of 10^4 powered trajectories together (Altman's P1 from points all round O1),
and RELMOT's sample deck of H.3 (each iterated case, ICASE 4 and 5, and the whole deck).
"""

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from jupyter_cache import get_cache

from hodolib.edition.execute import toc_chapters

ROOT = Path(__file__).resolve().parents[1]
TARGETS = {
    "clean build": 240.0,
    "no-change rebuild": 20.0,
    "one chapter changed": 60.0,
    "chapter execution": 60.0,
    "Culp Fig. 16-20 family": 30.0,
    "cw_propagate, 10^6 states": 0.5,
    "powered flight, 10^4 trajectories": 5.0,
    "Altman point functions, 10^6 points": 0.5,
    "RELMOT iterated case": 1.0,
    "RELMOT sample deck": 5.0,
}


def glued(cache, chapter, name):
    """A number a chapter glued, read from its executed notebook in the cache."""
    for record in cache.list_cache_records():
        if record.uri.endswith(chapter):
            nb = cache.get_cache_bundle(record.pk).nb
            for cell in nb.cells:
                for out in cell.get("outputs", []):
                    if out.get("metadata", {}).get("scrapbook", {}).get("name") == name:
                        # glue stores the value under a papermill-record MIME type
                        text = next(v for k, v in out["data"].items() if k.endswith("text/plain"))
                        return float(text)
    return None


def propagation(n_states=10**6, n_loop=10**5):
    """Seconds for cw_propagate on n_states states, and for a plain-Python loop over the same
    states (timed on n_loop of them and scaled); best of three runs each."""
    import math

    import numpy as np

    from hodolib.relative.motion import cw_propagate

    rng = np.random.default_rng(1972)
    states = rng.normal(size=(n_states, 6))
    times = rng.uniform(0, 10, n_states)
    # best of three after a warm-up call: the first call pays for page faults of the
    # 288 MB of matrices, not for the computation
    cw_propagate(states[:1000], times[:1000], 1.0)
    vectorised = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        cw_propagate(states, times, 1.0)
        vectorised = min(vectorised, time.perf_counter() - start)

    def one(x, y, z, vx, vy, vz, t):  # the CW solution written out, one state at a time
        s, c = math.sin(t), math.cos(t)
        return (
            (4 - 3 * c) * x + s * vx + 2 * (1 - c) * vy,
            6 * (s - t) * x + y + 2 * (c - 1) * vx + (4 * s - 3 * t) * vy,
            c * z + s * vz,
            3 * s * x + c * vx + 2 * s * vy,
            6 * (c - 1) * x - 2 * s * vx + (4 * c - 3) * vy,
            -s * z + c * vz,
        )

    rows = states[:n_loop].tolist()
    ts = times[:n_loop].tolist()
    loop = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        for row, t in zip(rows, ts, strict=True):
            one(*row, t)
        loop = min(loop, (time.perf_counter() - start) * n_states / n_loop)
    return vectorised, loop


def powered_flights(n=10**4):
    """Seconds to integrate n powered trajectories together (Altman's P1 from n points of
    O1: thrust 0.01 at 0.3 rad, V_e = 1, 20 time units, DOP853 at the default 1e-12);
    best of two."""
    import numpy as np

    from hodolib.hodograph import constant_angle, hodograph_state, integrate_cartesian

    r0, v0 = hodograph_state(1.0, 0.5, 0.0, np.linspace(-np.pi, np.pi, n, endpoint=False))
    program = constant_angle(0.01, 0.3, 1.0, 0.0, 20.0)
    best = float("inf")
    for _ in range(2):
        start = time.perf_counter()
        integrate_cartesian(r0, v0, 1.0, program, np.linspace(0.0, 20.0, 21))
        best = min(best, time.perf_counter() - start)
    return best


def altman_point_functions(n=10**6):
    """Seconds for each of Altman's time laws, hodograph transforms and curve geometries on
    n points of O1 (one call each, best of three), by name."""
    import numpy as np

    from hodolib.hodograph.areal import areal_map_point
    from hodolib.hodograph.complex_maps import (
        acceleration_map,
        dt1_position_to_velocity,
        dt2_velocity_to_acceleration,
        position_map,
        velocity_map,
    )
    from hodolib.hodograph.field_variations import propagate_variations
    from hodolib.hodograph.inverse_transforms import it3_acceleration_to_position
    from hodolib.hodograph.loci import time_since_periapsis
    from hodolib.hodograph.trajectory_field import acceleration_hodograph_frame
    from hodolib.numerics.plane_curves import curvature, parametric_arc_length

    phi = np.linspace(-3.0, 3.0, n)
    z, w, q = (
        position_map(1.0, 0.5, phi),
        velocity_map(1.0, 0.5, phi),
        acceleration_map(1.0, 0.5, phi),
    )
    tangent = 1j * np.exp(1j * phi)
    d1 = np.stack([np.cos(phi), np.sin(phi)], -1)
    d2 = np.stack([-np.sin(phi), np.cos(phi)], -1)
    calls = {
        "time law (5-3)": lambda: time_since_periapsis(1.0, 0.5, phi),
        "DT1": lambda: dt1_position_to_velocity(z, tangent),
        "DT2": lambda: dt2_velocity_to_acceleration(w, tangent),
        "IT3": lambda: it3_acceleration_to_position(q),
        "areal map point F": lambda: areal_map_point(1.0, 0.5, phi),
        "acceleration hodograph frame": lambda: acceleration_hodograph_frame(1.0, 0.5, phi),
        "curvature": lambda: curvature(d1, d2),
        "arc length": lambda: parametric_arc_length(d1, phi),
        "variations of Fig. 8-11": lambda: propagate_variations(1.0, 0.5, phi, 1e-3, 2e-3, 1e-3),
    }
    out = {}
    for name, call in calls.items():
        best = float("inf")
        for _ in range(3):
            start = time.perf_counter()
            call()
            best = min(best, time.perf_counter() - start)
        out[name] = best
    return out


def relmot_deck():
    """Seconds of the slowest iterated case (ICASE 4, 5) and of the whole sample deck."""
    from hodolib.relmot import run_deck

    run = run_deck("h3-sample", overrides=["R=4262.6"])
    iterated = max(r.seconds for r in run.results if r.icase in (4, 5))
    return iterated, run.seconds


def build(book, env):
    """Seconds for `make book`'s two steps: parallel execution, then Sphinx."""
    start = time.perf_counter()
    for command in (
        [sys.executable, "-m", "hodolib.edition.execute", str(book)],
        [sys.executable, "-m", "hodolib.edition.render", str(book), "-W", "-n", "--keep-going"]
        + ["-q"],
    ):
        run = subprocess.run(command, capture_output=True, text=True, env=env)
        if run.returncode != 0:
            sys.exit(f"build failed:\n{run.stdout[-3000:]}\n{run.stderr[-3000:]}")
    return time.perf_counter() - start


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
        # the latest execution of each chapter (a changed chapter has two records)
        latest = {}
        for r in sorted(cache.list_cache_records(), key=lambda r: r.pk):
            latest[Path(r.uri).relative_to(book).as_posix()] = r.data.get("execution_seconds")
        chapters = sorted(latest.items())
        family = glued(cache, "culp/03a-results.md", "t_family")
    width = max(len(name) for name, _ in rows + chapters) + 2
    failed = False
    print(f"on {os.cpu_count()} cores")
    print(f"{'build':{width}s} seconds")
    for name, seconds in rows:
        target = TARGETS.get(name.split(" (")[0])
        ok = target is None or seconds < target
        failed |= not ok
        note = "" if target is None else f"  (target < {target:g} s: {'ok' if ok else 'MISSED'})"
        print(f"{name:{width}s} {seconds:7.1f}{note}")
    print(f"\n{'chapter execution':{width}s} seconds  (target < 60 s each)")
    for name, seconds in chapters:
        ok = seconds < TARGETS["chapter execution"]
        failed |= not ok
        print(f"{name:{width}s} {seconds:7.1f}{'' if ok else '  MISSED'}")
    print()
    measured = [("Culp Fig. 16-20 family", family)]
    vectorised, loop = propagation()
    measured += [("cw_propagate, 10^6 states", vectorised), ("plain-Python loop, 10^6", loop)]
    measured.append(("powered flight, 10^4 trajectories", powered_flights()))
    for name, seconds in altman_point_functions().items():
        TARGETS[f"{name}, 10^6 points"] = TARGETS["Altman point functions, 10^6 points"]
        measured.append((f"{name}, 10^6 points", seconds))
    iterated, deck = relmot_deck()
    measured += [("RELMOT iterated case", iterated), ("RELMOT sample deck", deck)]
    for name, seconds in measured:
        if seconds is None:
            print(f"{name:{width}s}     n/a  (not found in the executed chapter)")
            failed = True
            continue
        target = TARGETS.get(name)
        ok = target is None or seconds < target
        failed |= not ok
        note = "" if target is None else f"  (target < {target:g} s: {'ok' if ok else 'MISSED'})"
        print(f"{name:{width}s} {seconds:7.2f}{note}")
    print(f"{'speed-up of the library':{width}s} {loop / vectorised:7.0f}x")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
