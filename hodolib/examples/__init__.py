"""The reports' worked examples, recomputed, next to the numbers the reports print.

A worked example is a case the report computes and prints numbers for: Culp's sample
multiple-impulse maneuver (III.b), Eades's ejected objects (III.4), his Table III.1 and his
thrusting particles (V.5). Each is *data* -- the printed numbers, with the line of the
report where they are printed -- and a recomputation by :mod:`hodolib`, one function per
kind of example:

- :mod:`hodolib.examples.culp` -- the sample maneuver and its parts;
- :mod:`hodolib.examples.eades_impulse` -- Examples I-VI of III.4 and the numerical check;
- :mod:`hodolib.examples.eades_table` -- the 15 cases of Table III.1, one parametrised case;
- :mod:`hodolib.examples.eades_thrust` -- the six cases of V.5;
- :mod:`hodolib.examples.eades_exact_intercept` -- the exact intercept of VI.3.1;
- :mod:`hodolib.examples.altman_ballistic` -- the book's own example for Altman's Section
  1.3, which prints no numbers: the ballistic orbit O1 from a state;
- :mod:`hodolib.examples.altman_powered` -- the book's own examples for Altman's Sections
  1.5 and 1.6: the powered arc P1 and an impulse;
- :mod:`hodolib.examples.altman_min_fuel` -- the minimum-fuel intermediate-thrust point of
  Altman 2.5.1;
- :mod:`hodolib.examples.altman_transforms` -- the direct hodograph transforms at one point
  of O1 (Altman 4.3);
- :mod:`hodolib.examples.altman_intercept` -- an orbit from its time locus and an intercept
  in time state space (Altman 5.3, 5.5);
- :mod:`hodolib.examples.altman_areal` -- the areal map of O1 (Altman 6.2-6.4);
- :mod:`hodolib.examples.altman_transfers` -- the family of powered transfers on which the
  criteria of Altman 8.5 are explored;
- :mod:`hodolib.examples.concordance` -- one orbit and one impulse in the three reports'
  pictures: Altman's hodographs, Culp's configuration space, Eades's relative motion.

Every example is registered under its catalogue id
(:data:`hodolib.examples.registry.EXAMPLES`) and returns a
dictionary of one form (:func:`hodolib.examples.registry.comparison`):

``id``, ``description``, ``line``
    the catalogue id, one line of description, the line of the report's text where the
    example starts;
``computed``
    the quantities recomputed (for an example computed in the report with an approximate
    scheme, one set per scheme, e.g. ``"euler"`` and ``"exact"``; ``compared`` names the
    one set against the print);
``printed``
    the numbers as the report prints them (the reference);
``difference``
    ``computed - printed``, of the structure of ``computed``;
``tolerance``
    ``{"value": ..., "reason": ...}``: the agreement to expect for each printed value, and
    why;
``within_tolerance``
    for each printed value, whether the difference is within its tolerance;
``errata``
    for each value outside its tolerance, the known erratum or open question that explains
    it (a difference that nothing explains raises).

Run ``python -m hodolib.examples ID`` to print one as JSON, ``--list`` for the ids with a
line of description each, ``--help`` for the keys.
"""

from hodolib.examples import (  # noqa: F401
    altman_areal,
    altman_ballistic,
    altman_intercept,
    altman_min_fuel,
    altman_powered,
    altman_transfers,
    altman_transforms,
    concordance,
    culp,
    eades_exact_intercept,
    eades_impulse,
    eades_table,
    eades_thrust,
)
from hodolib.examples.cli import main
from hodolib.examples.culp import (
    FIGURE_READING,
    FORMED_FROM,
    READ_OFF_FIGURES,
    SAMPLE_MANEUVER_INPUT,
    SAMPLE_MANEUVER_PRINTED,
    orbit_d_from_printed_inputs,
    sample_maneuver,
    sample_maneuver_values,
)
from hodolib.examples.registry import EXAMPLES, example

__all__ = [
    "EXAMPLES",
    "FIGURE_READING",
    "FORMED_FROM",
    "READ_OFF_FIGURES",
    "SAMPLE_MANEUVER_INPUT",
    "SAMPLE_MANEUVER_PRINTED",
    "example",
    "main",
    "orbit_d_from_printed_inputs",
    "sample_maneuver",
    "sample_maneuver_values",
]
