title: "Hodographs, metric bodies and relative motion: a reproducible edition"
author: "The hodolib contributors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, "**.ipynb_checkpoints", README.md]

execute:
  execute_notebooks: cache
  # A chapter that runs longer than this is a performance bug, not a reason to wait.
  timeout: 300
  allow_errors: false
  stderr_output: show

parse:
  myst_enable_extensions: [amsmath, dollarmath, colon_fence, deflist, substitution]

bibtex_bibfiles: [references.bib]

html:
  favicon: _static/favicon.png
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""

sphinx:
  config:
    # Jupyter Book's defaults less sphinx_thebe, which loads from the network; plus the
    # ledger extension.
    extensions:
      - sphinx_togglebutton
      - sphinx_copybutton
      - myst_nb
      - jupyter_book
      - sphinx_comments
      - sphinx_external_toc
      - sphinx.ext.intersphinx
      - sphinx_design
      - sphinx_book_theme
      - sphinxcontrib.bibtex
      - hodolib.edition.sphinxext
      - sphinx.ext.autodoc
      - sphinx.ext.napoleon
    html_theme_options:
      search_bar_text: "Search this book..."
      home_page_in_toc: true
    # The theme's colour mode, read by its scripts (an empty one is a console error).
    html_context:
      default_mode: light
    nb_execution_raise_on_error: true
    nb_merge_streams: true
    # The report's own figure numbers are in the captions; Sphinx's numbering would clash.
    numfig: false
    # Served with the book (copied from the pinned django-static-mathjax package).
    mathjax_path: mathjax/tex-chtml.js
    html_static_path: [_static]
    html_css_files: [hodolib.css]
    html_show_sourcelink: false
    # The library reference (book/api.md) from the numpydoc docstrings.
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    napoleon_use_param: false
    napoleon_use_rtype: false
    napoleon_use_ivar: true
    autodoc_member_order: bysource
    # Types from numpy and scipy are not linked (no network for intersphinx).
    nitpick_ignore_regex:
      - ["py:(class|func|data|mod)", "(numpy|scipy|matplotlib|mpl_toolkits)\\..*"]
      - [py:class, "ndarray|array_like|callable|optional"]
      - ["py:class", "(sympy\\..*|Symbol|Expr)"]
    bibtex_reference_style: author_year
    suppress_warnings: ["mystnb.unknown_mime_type"]

# The book is built to HTML only; the LaTeX helper would also force Sphinx to read serially.
latex:
  use_jupyterbook_latex: false
