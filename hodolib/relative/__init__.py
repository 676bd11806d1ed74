"""The relative motion of two orbiting particles (Eades 1972).

- :mod:`hodolib.relative.motion` -- the Clohessy-Wiltshire solution, the rotating frame,
  and the exact motion it approximates;
- :mod:`hodolib.relative.ellipse` -- the relative-motion ellipse, its drift, and its
  velocity ellipse (Eades's "hodograph" of the relative motion);
- :mod:`hodolib.relative.shell_coordinates` -- curvilinear shell coordinates;
- :mod:`hodolib.relative.line_of_sight` -- line-of-sight angles;
- :mod:`hodolib.relative.ejection` -- objects ejected from the target: their linear
  solution and its traces;
- :mod:`hodolib.relative.intercept` -- intercept and rendezvous;
- :mod:`hodolib.relative.second_order` -- the second-order correction;
- :mod:`hodolib.relative.thrusting` -- a particle under constant thrust;
- :mod:`hodolib.relative.fictitious_target` -- intercept on eccentric paths through a
  fictitious circular origin (Chapter VI);
- :mod:`hodolib.relative.triads` -- the exact relative position and speeds of two Kepler
  orbits in inclined planes, and the Euler rotations (Appendices F, G);
- :mod:`hodolib.relative.equal_period` -- two particles released together at a node on
  orbits of equal period, and their exact relative motion (Chapter VII);
- :mod:`hodolib.relative.cusps` -- where the traces of that motion have cusps;
- :mod:`hodolib.relative.hodograph_difference` -- the relative state as the difference of
  two orbits' velocity hodographs, turned into the rotating frame;
- :mod:`hodolib.relative.range_rate` -- range and range-rate of a relative state history;
- :mod:`hodolib.relative.reference_cases` -- the unit states and thrusts, scaled to a
  separation, that the thrusting checks share;
- :mod:`hodolib.relative.symbolic` -- sympy helpers for the linearised equations: truncated
  series and closed-form solutions as functions.
"""
