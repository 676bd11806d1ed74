"""Input checking shared by every module.

Each function converts its argument to a float array and raises :class:`ValueError`
naming the argument, the offending value and the valid range, so that a bad input is
reported at the public function that received it, not deep inside numpy.
"""

import numpy as np


def _first_bad(x, bad):
    """Return the first offending entry of ``x`` where the mask ``bad`` holds, as a float."""
    return float(np.asarray(x)[bad].ravel()[0])


def finite(name, x):
    """Return ``x`` as a float array, raising if any entry is NaN or infinite.

    Examples
    --------
    >>> finite("r", [1.0, 2.0])
    array([1., 2.])
    >>> finite("r", [1.0, float("nan")])
    Traceback (most recent call last):
    ...
    ValueError: r must be finite; got nan
    """
    try:
        arr = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(
            f"{name} must be a real number or array of real numbers; got {x!r}"
        ) from exc
    bad = ~np.isfinite(arr)
    if bad.any():
        raise ValueError(f"{name} must be finite; got {_first_bad(arr, bad)!r}")
    return arr


def in_range(name, x, low=-np.inf, high=np.inf, *, low_open=False, high_open=False):
    """Return ``x`` as a finite float array, raising if any entry leaves the interval.

    Parameters
    ----------
    name : str
        Name of the argument, used in the message.
    x : array_like
        Values to check.
    low, high : float
        Interval ends.
    low_open, high_open : bool
        Whether the corresponding end is excluded.

    Examples
    --------
    >>> in_range("e", 0.5, 0.0, 1.0, high_open=True)
    array(0.5)
    >>> in_range("e", 1.0, 0.0, 1.0, high_open=True)
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1); got 1.0
    """
    arr = finite(name, x)
    bad = (arr <= low if low_open else arr < low) | (arr >= high if high_open else arr > high)
    if bad.any():
        lo = "(" if low_open else "["
        hi = ")" if high_open else "]"
        rng = f"{lo}{_fmt(low)}, {_fmt(high)}{hi}"
        raise ValueError(f"{name} must lie in {rng}; got {_first_bad(arr, bad)!r}")
    return arr


def positive(name, x):
    """Return ``x`` as a finite float array, raising unless every entry is > 0.

    Examples
    --------
    >>> positive("mu", 398600.4418)
    array(398600.4418)
    >>> positive("mu", -1)
    Traceback (most recent call last):
    ...
    ValueError: mu must lie in (0, inf]; got -1.0
    """
    return in_range(name, x, 0.0, np.inf, low_open=True)


#: For each kind of orbit, the eccentricities it admits, as ``(low, high, low_open,
#: high_open, noun)``. An "ellipse" includes the circle; a "noncircular ellipse" excludes
#: it, for the quantities (the true anomaly, the argument of periapsis) that a circle
#: leaves undefined.
ORBIT_KINDS = {
    "conic": (0.0, np.inf, False, True, "a conic"),
    "ellipse": (0.0, 1.0, False, True, "an ellipse"),
    "noncircular ellipse": (0.0, 1.0, True, True, "a noncircular ellipse"),
    "closed": (0.0, 1.0, False, False, "an ellipse or its degenerate limit"),
    "hyperbola": (1.0, np.inf, True, True, "a hyperbola"),
    "open": (1.0, np.inf, False, True, "an escape orbit"),
}


def eccentricity(e, orbit="conic", name="e"):
    """Return the eccentricity ``e`` as a float array, raising unless ``orbit`` admits it.

    The one validator of an eccentricity: every public function of the library that takes
    one calls it with the kind of orbit it handles, and its internal kernels trust the
    result.

    Parameters
    ----------
    e : array_like
        Eccentricities to check.
    orbit : str
        One of :data:`ORBIT_KINDS`: ``"conic"`` [0, inf), ``"ellipse"`` [0, 1),
        ``"noncircular ellipse"`` (0, 1), ``"closed"`` [0, 1] (the degenerate e = 1
        included), ``"hyperbola"`` (1, inf) or ``"open"`` [1, inf).
    name : str
        The argument's name, used in the message.

    Examples
    --------
    >>> eccentricity(0.3, "ellipse")
    array(0.3)
    >>> eccentricity([0.2, 1.0], "ellipse")
    Traceback (most recent call last):
    ...
    ValueError: e must lie in [0, 1) for an ellipse; got 1.0
    >>> eccentricity(0.0, "noncircular ellipse", name="e0")
    Traceback (most recent call last):
    ...
    ValueError: e0 must lie in (0, 1) for a noncircular ellipse; got 0.0
    """
    try:
        low, high, low_open, high_open, noun = ORBIT_KINDS[orbit]
    except KeyError:
        raise ValueError(
            f"orbit must be one of {', '.join(map(repr, ORBIT_KINDS))}; got {orbit!r}"
        ) from None
    arr = finite(name, e)
    bad = (arr <= low if low_open else arr < low) | (arr >= high if high_open else arr > high)
    if bad.any():
        rng = f"{'(' if low_open else '['}{_fmt(low)}, {_fmt(high)}{')' if high_open else ']'}"
        raise ValueError(f"{name} must lie in {rng} for {noun}; got {_first_bad(arr, bad)!r}")
    return arr


def vectors(name, x, dims=(2, 3)):
    """Return ``x`` as a finite float array whose last axis has a length in ``dims``.

    Examples
    --------
    >>> vectors("r", [[1.0, 0.0, 0.0]]).shape
    (1, 3)
    >>> vectors("r", [1.0, 0.0, 0.0, 0.0])
    Traceback (most recent call last):
    ...
    ValueError: r must have shape (..., 2) or (..., 3); got shape (4,)
    """
    arr = finite(name, x)
    if arr.ndim == 0 or arr.shape[-1] not in dims:
        want = " or ".join(f"(..., {d})" for d in dims)
        raise ValueError(f"{name} must have shape {want}; got shape {arr.shape}")
    return arr


def complex_finite(name, z):
    """Return ``z`` as a complex array with finite parts, raising otherwise.

    Examples
    --------
    >>> complex_finite("w", [1 + 2j, 3])
    array([1.+2.j, 3.+0.j])
    >>> complex_finite("w", [1j, complex("nan")])
    Traceback (most recent call last):
    ...
    ValueError: w must be finite; got (nan+0j)
    """
    try:
        arr = np.asarray(z, dtype=complex)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a complex number or array; got {z!r}") from exc
    bad = ~np.isfinite(arr)
    if bad.any():
        raise ValueError(f"{name} must be finite; got {complex(arr[bad].ravel()[0])!r}")
    return arr


def nonzero(name, x, what):
    """Raise unless every entry of ``x`` (real or complex) is nonzero; ``what`` says why.

    Examples
    --------
    >>> nonzero("z", np.array([1j, 2.0]), "the centre is excluded")
    >>> nonzero("z", np.array([1j, 0.0]), "the centre is excluded")
    Traceback (most recent call last):
    ...
    ValueError: z must not be 0 (the centre is excluded); got 0j
    """
    bad = np.asarray(x) == 0
    if np.any(bad):
        raise ValueError(
            f"{name} must not be 0 ({what}); got {complex(np.asarray(x)[bad].ravel()[0])!r}"
        )


def _fmt(v):
    if np.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v:g}"
