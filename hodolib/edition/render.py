"""Render the executed book to HTML with Sphinx reading and writing on every core.

    python -m hodolib.edition.render book [--jobs N] [jupyter-book build options]

``jupyter-book build`` runs Sphinx on one process: its command line has no ``--jobs``.
This runs the same command with Sphinx's parallel build (MyST-NB and the ledger extension
are parallel-safe; the ledger's records are merged from each reading process). The
chapters must already be executed into the cache (``python -m hodolib.edition.execute``):
rendering then only reads the cached outputs.
"""

import argparse
import functools
import os
import sys


def _parallel_safe(setup):
    @functools.wraps(setup)
    def wrapped(app):
        return {**(setup(app) or {}), "parallel_read_safe": True, "parallel_write_safe": True}

    return wrapped


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="python -m hodolib.edition.render", description=__doc__.split("\n\n")[0]
    )
    parser.add_argument("book", help="the book's source folder")
    parser.add_argument(
        "--jobs", type=int, default=os.cpu_count() or 1, help="Sphinx processes (default: cores)"
    )
    args, rest = parser.parse_known_args(argv)
    if args.jobs < 1:
        parser.error(f"--jobs must be at least 1; got {args.jobs}")

    import sphinx_multitoc_numbering
    from jupyter_book import sphinx as jb_sphinx
    from jupyter_book.cli.main import main as jupyter_book_cli

    # `build` imports build_sphinx from its module when it runs: give it the job count there.
    jb_sphinx.build_sphinx = functools.partial(jb_sphinx.build_sphinx, jobs=args.jobs)
    # sphinx-external-toc always loads sphinx-multitoc-numbering, which does not declare
    # itself parallel-safe, so Sphinx would fall back to a serial read. It only replaces the
    # numbering of toctrees, which Sphinx runs in the main process after the readers merge.
    sphinx_multitoc_numbering.setup = _parallel_safe(sphinx_multitoc_numbering.setup)
    return jupyter_book_cli(["build", args.book, *rest], standalone_mode=False)


if __name__ == "__main__":
    sys.exit(main())
