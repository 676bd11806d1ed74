"""Show that the second numeric environment changes the low bits of results.

    python scripts/numeric_env_probe.py VAR=VALUE [VAR=VALUE ...]

`make second-env` executes every chapter again with OpenBLAS forced to another core type,
numpy's SIMD dispatch narrowed and one thread. That run proves something only if those
settings change what the computations give. This script computes a few probes, of the kinds
the chapters lean on (elementary functions, a matrix product, a linear solve, an SLSQP
optimisation), once in this environment and once in a subprocess with the given variables,
and prints how many values differ and by how much. It fails if none differs: a second
environment that changes nothing tests nothing.
"""

import json
import os
import subprocess
import sys

import numpy as np


def probes():
    """Values whose low bits depend on SIMD kernels, BLAS kernels and summation order."""
    from scipy.optimize import minimize

    rng = np.random.default_rng(1966)
    x = rng.uniform(-20.0, 20.0, 100_000)
    a = rng.normal(size=(300, 300))
    b = rng.normal(size=300)

    def rosen(z):
        return float(np.sum(100.0 * (z[1:] - z[:-1] ** 2) ** 2 + (1 - z[:-1]) ** 2))

    result = minimize(
        rosen,
        np.full(8, 0.3),
        method="SLSQP",
        constraints=[{"type": "eq", "fun": lambda z: a[:8, :8] @ z @ z - 5.0}],
        options={"ftol": 1e-15, "maxiter": 500},
    )
    return {
        "sin, exp, log": np.concatenate([np.sin(x), np.exp(x / 4), np.log(np.abs(x))]),
        "matrix product": (a @ a).ravel(),
        "linear solve": np.linalg.solve(a, b),
        "SLSQP": result.x,
    }


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv == ["--emit"]:
        print(json.dumps({k: v.tolist() for k, v in probes().items()}))
        return 0
    if not argv or any("=" not in a for a in argv):
        print(__doc__)
        return 2
    env = dict(os.environ, **dict(a.split("=", 1) for a in argv))
    out = subprocess.run(
        [sys.executable, __file__, "--emit"], env=env, capture_output=True, text=True, check=True
    )
    there = {k: np.array(v) for k, v in json.loads(out.stdout).items()}
    here = probes()
    changed = 0
    print("second numeric environment:", " ".join(argv))
    for name, values in here.items():
        other = there[name]
        differ = values != other
        scale = np.maximum(np.abs(values), np.finfo(float).tiny)
        rel = float((np.abs(values - other) / scale).max())
        changed += int(differ.sum())
        print(
            f"  {name}: {int(differ.sum())} of {values.size} values differ, max relative {rel:.1e}"
        )
    if not changed:
        print("no value changed: the second environment would test nothing", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
