"""The registry of worked examples and the one form every example's output takes.

An example is registered under its catalogue id with a one-line description, the line of
the report's text where it starts, and the function that recomputes it. Every function
returns its result through :func:`comparison`, so that every output carries the same keys
(see :mod:`hodolib.examples`).
"""

import difflib
import math
from typing import NamedTuple

__all__ = ["EXAMPLES", "Example", "comparison", "example", "register"]


class Example(NamedTuple):
    """A registered worked example.

    Attributes
    ----------
    id : str
        Catalogue id, e.g. ``"culp:example:sample-maneuver"``.
    description : str
        One line: what is recomputed.
    line : int
        Line of the report's OCR text where the example starts (as in the catalogue).
    function : callable
        No arguments; returns the output dictionary (:func:`comparison`).
    """

    id: str
    description: str
    line: int
    function: object

    def run(self):
        """Recompute the example: the output dictionary of :func:`comparison`."""
        return self.function()


#: The registry, catalogue id to :class:`Example`, filled as the modules of the package
#: are imported.
#: The registered examples, by catalogue id.
EXAMPLES = {}


def register(item_id, description, line, function):
    """Add an example to :data:`EXAMPLES`.

    Parameters
    ----------
    item_id : str
        Catalogue id; registering it twice is an error.
    description : str
        One line, shown by ``python -m hodolib.examples --list``.
    line : int
        Line of the report's seed text where the example starts, > 0.
    function : callable
        Returns the example's output.

    Returns
    -------
    Example

    Examples
    --------
    >>> register("culp:example:sample-maneuver", "twice", 815, dict)
    Traceback (most recent call last):
    ...
    ValueError: the example 'culp:example:sample-maneuver' is registered already
    """
    if item_id in EXAMPLES:
        raise ValueError(f"the example {item_id!r} is registered already")
    if "\n" in description or not description.strip():
        raise ValueError(f"the description of {item_id!r} must be one non-empty line")
    if int(line) != line or line < 1:
        raise ValueError(f"line must be a positive integer; got {line!r}")
    EXAMPLES[item_id] = Example(item_id, description, int(line), function)
    return EXAMPLES[item_id]


def example(item_id):
    """Recompute one worked example.

    Parameters
    ----------
    item_id : str
        A catalogue id among :data:`EXAMPLES`.

    Returns
    -------
    dict
        The output of :func:`comparison` (the keys are described in
        :mod:`hodolib.examples`).

    Raises
    ------
    ValueError
        For an id that is not a registered example, naming the closest ids.

    Examples
    --------
    >>> out = example("eades:example:III.4-ex-I")
    >>> out["id"], out["within_tolerance"]["trajectory_centre_v"]
    ('eades:example:III.4-ex-I', True)
    >>> example("eades:example:III.4-ex-VII")
    Traceback (most recent call last):
    ...
    ValueError: no worked example 'eades:example:III.4-ex-VII'; did you mean eades:example:III.4-ex-VI, ...
    """  # noqa: E501
    if item_id not in EXAMPLES:
        close = difflib.get_close_matches(item_id, list(EXAMPLES), n=3, cutoff=0.6)
        hint = (
            f"did you mean {', '.join(close)}?"
            if close
            else "`python -m hodolib.examples --list` lists them"
        )
        raise ValueError(f"no worked example {item_id!r}; {hint}")
    return EXAMPLES[item_id].run()


def _flat(d):
    return {k: float(v) for k, v in d.items()}


def comparison(
    item_id, computed, printed, tolerance, reason, *, errata=None, compared=None, **extra
):
    """The output of a worked example: what was recomputed, set beside what is printed.

    Parameters
    ----------
    item_id : str
        The example's catalogue id.
    computed : dict
        Name to recomputed value; or, for an example recomputed by several schemes,
        scheme to such a dictionary (``compared`` then names the one compared with the
        print).
    printed : dict
        Name to the number the report prints, for every compared quantity; every key is
        in ``computed`` (of each scheme).
    tolerance : dict
        Name to the agreement to expect, > 0 (or 0 for an exact number), one per printed
        key.
    reason : str
        Where the tolerances come from.
    errata : dict, optional
        Name to a sentence naming the known erratum or open question that explains a
        difference beyond the tolerance.
    compared : str, optional
        For several schemes, the one compared with the print.
    **extra
        Further entries of the output (each JSON-serialisable).

    Returns
    -------
    dict
        ``id``, ``description``, ``line``, ``computed``, ``printed``, ``difference``
        (``computed - printed``, of the structure of ``computed``), ``tolerance``
        (``{"value": ..., "reason": ...}``), ``within_tolerance`` (name to bool, for the
        compared values), ``errata`` and the ``extra`` entries.

    Raises
    ------
    ValueError
        For a printed key without a computed value or a tolerance, an erratum for a key
        that is not printed, or a difference beyond the tolerance that no erratum names.

    Examples
    --------
    >>> out = comparison("culp:example:sample-maneuver", {"x": 1.0004}, {"x": 1.0},
    ...                  {"x": 5e-4}, "half a unit")
    >>> out["within_tolerance"], round(out["difference"]["x"], 6)
    ({'x': True}, 0.0004)
    >>> comparison("culp:example:sample-maneuver", {"x": 1.1}, {"x": 1.0}, {"x": 5e-4}, "r")
    Traceback (most recent call last):
    ...
    ValueError: culp:example:sample-maneuver: x differs from the print by 0.1 > 0.0005 and no erratum names it
    """  # noqa: E501
    errata = dict(errata or {})
    schemes = compared is not None
    if schemes and compared not in computed:
        raise ValueError(f"{item_id}: no scheme {compared!r} among {sorted(computed)}")
    values = computed[compared] if schemes else computed
    printed = _flat(printed)
    for k in printed:
        if k not in values or k not in tolerance:
            raise ValueError(f"{item_id}: the printed {k!r} needs a computed value and a tolerance")
    for k in errata:
        if k not in printed:
            raise ValueError(f"{item_id}: erratum for {k!r}, which is not a printed value")
    tolerance = {k: float(tolerance[k]) for k in printed}
    if schemes:
        computed = {s: _flat(c) for s, c in computed.items()}
        difference = {s: {k: c[k] - printed[k] for k in printed} for s, c in computed.items()}
        compared_difference = difference[compared]
    else:
        computed = _flat(computed)
        difference = {k: computed[k] - printed[k] for k in printed}
        compared_difference = difference
    within = {}
    for k in printed:
        d = compared_difference[k]
        if not math.isfinite(d):
            raise ValueError(f"{item_id}: the difference of {k!r} is not finite")
        within[k] = abs(d) <= tolerance[k]
        if not within[k] and k not in errata:
            raise ValueError(
                f"{item_id}: {k} differs from the print by {abs(d):.3g} > {tolerance[k]:.3g} "
                "and no erratum names it"
            )
    desc = EXAMPLES[item_id] if item_id in EXAMPLES else None
    out = {
        "id": item_id,
        "description": desc.description if desc else None,
        "line": desc.line if desc else None,
        "computed": computed,
        "printed": printed,
        "difference": difference,
        "tolerance": {"value": tolerance, "reason": reason},
        "within_tolerance": within,
        "errata": errata,
    }
    if schemes:
        out["compared"] = compared
    out.update(extra)
    return out
