# Jupyter Book 1.x configuration: the Robotics 1 midterm of 22 November 2024, solved.
title: "Robotics 1 — Midterm of 22 November 2024, solved"
author: "The Robotics 1 book authors"
copyright: "2026"
logo: ""
only_build_toc_files: true
exclude_patterns: [_build, .venv, node_modules, .pytest_cache, "**.ipynb_checkpoints", README.md, CONTRIBUTING.md,
  # Sphinx also applies these to _static: of MathJax the pages load only
  # es5/startup.js and the components it loads (see mathjax3_config below:
  # TeX input, CommonHTML output and its fonts, TeX extensions on demand,
  # assistive MathML); the combined bundles (tex-*.js), SVG output, other
  # inputs, the CDN loader latest.js and node would only weigh on the copy.
  "mathjax/es5/tex-*.js", "mathjax/es5/tex-svg*.js", "mathjax/es5/tex-mml-svg.js",
  "mathjax/es5/mml-*.js", "mathjax/es5/latest.js", "mathjax/es5/node-main.js",
  "mathjax/es5/output/svg.js", "mathjax/es5/output/svg/**"]

execute:
  # The book renders the outputs stored in the notebooks; `./run test` has
  # just verified them with strict nbval, so nothing is executed twice.
  # `./run refresh` re-executes them when they must change.
  execute_notebooks: "off"
  allow_errors: false

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - linkify
    - substitution

html:
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_download_button: true     # each chapter's notebook can be downloaded from its page
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: ""
  binderhub_url: ""
  colab_url: ""
  thebe: false

sphinx:
  # puts _ext/ on sys.path for the book's own extensions robotics1_live,
  # robotics1_a11y, robotics1_student and robotics1_highlight (listed in config.extensions below, like
  # every other extension)
  local_extensions:
    robotics1_live: _ext/
    robotics1_a11y: _ext/
    robotics1_student: _ext/
    robotics1_highlight: _ext/
  config:
    # The full extension list (it replaces Jupyter Book's default list, so add
    # a new extension HERE, not under `extra_extensions`, which this overrides).
    # It is Jupyter Book's default list without `sphinx_thebe`: thebe would
    # load its JavaScript from unpkg.com, and the book must work offline
    # (there is no kernel in the static HTML anyway).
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
      - sphinx_exercise
      - sphinx.ext.autodoc
      - sphinx.ext.napoleon
      - robotics1_live          # _ext/robotics1_live.py: the live Play widgets (see its docstring)
      - robotics1_a11y          # _ext/robotics1_a11y.py: folded code cells named by their visible text
      - robotics1_student       # _ext/robotics1_student.py: each chapter links its student notebook
      - robotics1_highlight     # _ext/robotics1_highlight.py: code without the spans that change nothing
    # MathJax 3 is served by the book itself (no CDN): _static/mathjax is a
    # symlink to node_modules/mathjax, which `./run build` installs with
    # `npm ci` from package-lock.json; Sphinx copies it to _build/html/_static.
    #
    # The pages load MathJax's startup component and only the components they
    # need (about 0.65 MB instead of the 1.17 MB of the combined
    # tex-mml-chtml.js, which also carries MathML input and the 0.43 MB
    # context menu): TeX input (with autoload, so \boldsymbol etc. load on
    # demand), CommonHTML output, and the hidden MathML that screen readers
    # read (assistive-mml), and lazy typesetting (ui/lazy) of the solutions:
    # a formula inside a solution is typeset when it comes near the screen,
    # so the hundreds of formulas of the closed solutions cost nothing until
    # the reader opens one (the page's load event no longer waits for them);
    # everything else (statements, captions, prose, the API page) is typeset
    # at once (lazyAlwaysTypeset: every child of a section that is neither a
    # section nor a solution nor inside one). Before printing, print.js opens the solutions
    # and has MathJax typeset what is left.
    mathjax_path: mathjax/es5/startup.js
    mathjax3_config:
      loader:
        load: [input/tex, output/chtml, a11y/assistive-mml, ui/lazy]
      options:
        lazyAlwaysTypeset: [".bd-article section > :not(section, .solution, .solution *)"]
    # The theme's colour mode when the reader has not chosen one (without it,
    # an empty mode logs a console error on every page). Light: the figures
    # are drawn for a light background.
    html_context:
      default_mode: light
    # Search results without the page excerpts: an excerpt is fetched with
    # fetch(), which browsers refuse for a book opened from disk (file://).
    html_show_search_summary: false
    # The API page (book/api.md) is autodoc + napoleon over numpydoc
    # docstrings. Parameter and return types are shown as text, not links;
    # nitpicky mode still checks every real cross-reference (:func:, :class:,
    # :mod: to robotics1), and ignores only what cannot be a link target: the
    # prose of numpydoc types ("array_like, shape (3, 3)", '{"regular", ...}',
    # "float array") and classes of external libraries (no intersphinx: the
    # build is offline).
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    napoleon_use_param: false
    napoleon_use_rtype: false
    nitpick_ignore_regex:
      - [py:class, '[a-z_-]+']                         # array, array_like, shape, optional, sequence, lists, ...
      - [py:class, '[0-9]+']                           # the 3 of "shape (3, 3)"
      - [py:class, '.*[\s"''{}/()\[\]].*']           # prose: "float array", '{"regular", "singular"}'
      - [py:class, '.*\.']                             # a sentence ending in a period
      - ['py:.*', '(numpy|np|sympy|sp|matplotlib|mpl_toolkits|scipy|IPython|ipywidgets|pathlib)(\..*)?']
    nb_output_stderr: warn      # stderr in a stored output (e.g. a warning) fails the -W build
    nb_merge_streams: true
    numfig: false               # figures keep the exam's numbering (Fig. 1 ... 7), see CONTRIBUTING.md
    exercise_style: solution_follow_exercise   # a solution block is titled just "Solution"
    html_static_path: [_static]
    # _templates/layout.html: the theme's layout without its header bar (whose
    # hidden sidebar toggles took the click handlers from the visible ones,
    # and whose search box duplicated the sidebar's) and without fontawesome.js
    templates_path: [_templates]
    html_css_files: [book.css, players.css, practice.css, print.css]   # players.css: icons of the animation players
    # book.js: focusable boxes that scroll sideways (see the file); check-answer.js: the
    # practice pages' answer boxes; print.js: the book on paper (all the book's own, no CDN)
    html_js_files: [book.js, check-answer.js, print.js]
    suppress_warnings: ["mystnb.unknown_mime_type"]
    nb_ipywidgets_js: {}        # widgets have static stand-ins in the HTML; load no widget JS
