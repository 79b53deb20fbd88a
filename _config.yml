# Jupyter Book 1 configuration of the course-book site. Build it with `python -m grader site`
# (vendors the offline JavaScript first, then runs `jupyter-book build . -W`); see grader/site/build.py.
# The site must work with no network and must not publish sources (docs/design.md, sections 4, 7).
title: Robot Kinematics
author: Robot Kinematics course team
copyright: "2026"
logo: ""

only_build_toc_files: true
# Never build an exercise master (it holds solutions and hidden tests), the build output or the tooling.
exclude_patterns:
  - _build
  - "**/_build"
  - "**/.ipynb_checkpoints"
  - "**/master*"
  - "**/*-master.ipynb"
  - "**/*.master.ipynb"
  # MathJax for Node.js, which typesets the math when the site is built: not a file of the site
  - vendor/mathjax/node-main.js
  - "**/autograder/**"
  - "**/student/**"
  - "**/node_modules"
  # CI makes its virtual environment inside the repo: never walk it (thousands of .md files)
  - .venv
  - venv
  - .git
  - .hypothesis
  - book/_static
  - solutions
  - grader
  - tests
  - benchmarks
  - README.md
  - .pytest_cache

execute:
  # Cached execution, kept honest by grader/site/build.py: the jupyter cache keys on a notebook's code
  # cells only, so build_site() wipes it whenever solutions/ or book/kinlab/ change (see
  # benchmarks/README.md for why cache beats force here). The cache lives in _build/.jupyter_cache.
  execute_notebooks: cache
  # Exercise pages are student views: their functions are left to implement, so never run them.
  exclude_patterns: ["*exercise.ipynb"]
  timeout: 120
  allow_errors: false
  raise_on_error: true
  # stderr in a page is a warning, and -W turns it into a failed build.
  stderr_output: warn

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - substitution
  myst_dmath_double_inline: true
  myst_url_schemes: [mailto, http, https]

html:
  # A favicon of our own: without one the browser asks for /favicon.ico and gets a 404.
  favicon: book/_static/favicon.svg
  use_edit_page_button: false
  use_repository_button: false
  use_issues_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  extra_footer: ""

# No launch buttons of any kind: no network to run them, and they would publish the sources.
launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""
  deepnote_url: ""

repository:
  url: ""
  path_to_book: ""
  branch: main

latex:
  latex_engine: xelatex

sphinx:
  recursive_update: true
  config:
    # Jupyter Book 1.0.4's default extensions without sphinx_thebe: it would put a Binder
    # configuration and an unpkg.com script URL into every page. (sphinx_comments stays: Jupyter
    # Book always passes its config; with both services off it adds nothing.)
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
      # The exercises' student views (book/<chapter>/exercise.ipynb), regenerated when a master
      # or the cases change; see grader/site/exercises.py.
      - grader.site.exercises
      # Pages for a phone on a slow network: deferred scripts, widget state out of the page
      # (posters meanwhile), image sizes and full-size links, meta descriptions, named sidebar
      # toggles; see grader/site/html.py.
      - grader.site.html
      # Pages with a 3D view a reader can turn (book/kinlab/view3d.py) load frames3d.js, which
      # loads the vendored three.js when a view comes near; see grader/site/frames3d.py.
      - grader.site.frames3d
      # The theme's icon fonts (Font Awesome, 156 KB for the solid one) cut down to the icons the
      # site shows, a few KB; see grader/site/fonts.py.
      - grader.site.fonts
      # The math typeset when the site is built (Node.js and the vendored MathJax), MathJax
      # itself loaded only for its menu; see grader/site/math.py.
      - grader.site.math
    # Theme templates of ours: the search scripts deferred, no fontawesome.js, the search
    # field's name matching its text.
    templates_path: [grader/site/assets/templates]
    language: en
    # Privacy (docs/design.md section 4): publish no page sources.
    html_copy_source: false
    html_show_sourcelink: false
    # pydata-sphinx-theme logs a console error on a first visit when no default mode is set.
    html_context: {default_mode: auto}
    html_theme_options:
      use_download_button: false
      use_fullscreen_button: true
      use_source_button: false
      search_bar_text: Search this book...
    # Offline assets (docs/design.md section 7), vendored by grader/site/build.py into book/_static/vendor/.
    # Relative paths are relative to the site's _static/ folder.
    html_static_path: [book/_static]
    # Copied to the site root: /favicon.ico, which browsers fetch for pages without an icon link
    # (the root index.html redirect of sphinx-external-toc).
    html_extra_path: [book/_static/root]
    html_js_files:
      # ipywidgets 8 typesets with the MathJax 2 API; the site has MathJax 3, loaded by
      # math-fit.js. After math-fit.js.
      - [mathjax2-bridge.js, {defer: defer, priority: 600}]
      # Puts the build's typeset math in place as the reader comes near (grader/site/math.py),
      # and loads MathJax (mathjax_path) when a reader opens its menu on an equation.
      - [math-fit.js, {defer: defer, priority: 400}]
    html_css_files: [site.css]
    mathjax_path: vendor/mathjax/tex-chtml.js
    # On widget pages only: a small loader that fetches the widget state and code (RequireJS,
    # widgets-config.js, the html-manager's embed-amd.js) when a reader nears a widget.
    nb_ipywidgets_js:
      widgets-loader.js: {defer: defer}
