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
- :mod:`hodolib.relative.reference_cases` -- the unit states and thrusts, scaled to a
  separation, that the thrusting checks share;
- :mod:`hodolib.relative.symbolic` -- sympy helpers for the linearised equations: truncated
  series and closed-form solutions as functions.
"""
