"""The edition's machinery: what the book uses to verify and show the reports.

Physics modules never import this package.

- :mod:`hodolib.edition.verify` -- the three verification layers the chapters call;
- :mod:`hodolib.edition.ledger` -- the catalogue (``catalog/*.csv``) and the ledger;
- :mod:`hodolib.edition.sphinxext` -- collects the records and renders the ledger pages;
- :mod:`hodolib.edition.plotting` -- drawing primitives and deterministic figure files.
"""
