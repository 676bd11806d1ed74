"""The edition's machinery: what the book uses to verify and show the reports.

Physics modules never import this package.

- :mod:`hodolib.edition.verify` -- the three verification layers the chapters call;
- :mod:`hodolib.edition.ledger` -- the catalogue (``catalog/*.csv``) and the ledger;
- :mod:`hodolib.edition.execute` -- executes the chapters in parallel into the cache;
- :mod:`hodolib.edition.sphinxext` -- collects the records and renders the ledger pages;
- :mod:`hodolib.edition.plotting` -- deterministic figure files and the first drawing
  primitives (conics, cones, vectors, angles);
- :mod:`hodolib.edition.drawing` -- labels placed clear of collisions, tick points,
  direction arrows, equal-aspect panels, legends clear of the data;
- :mod:`hodolib.edition.figure_layout` -- what a reader sees of a figure's layout.
"""
