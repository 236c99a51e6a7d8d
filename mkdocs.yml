# The fourbar textbook. `mkdocs build --strict` alone builds everything (computed blocks,
# figures, reference); `mkdocs serve` rebuilds when a lecture, the package or the site layer
# changes. How it works: docs/instructors/writing.md.
site_name: Four-bar linkage kinematics
site_description: >-
  A course on the velocity and acceleration kinematics of planar 4R linkages, with every
  equation, table and number computed by the fourbar package at build time.
site_url: !ENV [SITE_URL, ""]
# The repository's link in the header and each page's edit button, only when the build is
# given one (REPO_URL, its shown name REPO_NAME; REPO_EDIT_URI is the edit path below it,
# GitLab: "-/edit/main/"). The header shows no star or fork counts: those would be fetched
# from another host.
repo_url: !ENV [REPO_URL, null]
repo_name: !ENV [REPO_NAME, null]
copyright: Text and code of this book are MIT licensed.

docs_dir: docs          # lectures/ are added by scripts/site/hooks.py (on_files), not symlinked
site_dir: site
use_directory_urls: true

hooks:
  - scripts/site/hooks.py

watch:
  - lectures
  - fourbar
  - scripts/site

exclude_docs: |
  overrides/
  assets/katex/README.md
  assets/katex/*.js

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

nav:
  - Home: index.md
  - Lectures:
      - lectures/index.md
      - 1. The planar 4R: lectures/01-the-planar-4r.md
      - 2. Algebraic input-output equations: lectures/02-algebraic-io-equations.md
      - 3. Velocity ratios: lectures/03-velocity.md
      - 4. Instant centres: lectures/04-instant-centres.md
      - 5. Extreme velocity ratios: lectures/05-extreme-ratios.md
      - 6. Acceleration: lectures/06-acceleration.md
      - 7. Transmission and circuits: lectures/07-transmission.md
      - 8. Coupler curves: lectures/08-coupler-curves.md
      - 9. Jerk: lectures/09-jerk.md
      - Linkage explorer: explorer.md
      - The whole book (printable, PDF): print.md
      - Run this book: run.md
  - Instructors:
      - instructors/index.md
      - Writing lectures: instructors/writing.md
      - Assignments and problem sets: instructors/assignments.md
      - Practice sets: instructors/practice.md
      - "LMS route 1: keyed sheets": instructors/lms-keyed.md
      - "LMS route 2: a Moodle pool": instructors/lms-pool.md
      - PrairieLearn questions: instructors/lms-prairielearn.md
      - Hosting the book: instructors/hosting.md
  - Reference:
      - reference/index.md
      - Notation: notation.md
      - Python API: reference/api.md
      - Command line: reference/cli.md
      - Verification and errata: reference/verification.md
      - Bibliography: bibliography.md

theme:
  name: material
  custom_dir: docs/overrides
  language: en
  font: false           # no Google Fonts: the system font stack, nothing from another host
  icon:
    logo: material/cog-transfer-outline
  features:
    - navigation.tabs
    - navigation.sections
    - navigation.indexes
    - navigation.top
    - navigation.footer
    - search.highlight
    - search.suggest
    - content.code.copy
    - content.action.edit
    - content.tabs.link
    - toc.follow
  palette:
    - media: "(prefers-color-scheme: light)"
      scheme: default
      primary: indigo
      accent: deep orange
      toggle:
        icon: material/weather-night
        name: Switch to the dark palette
    - media: "(prefers-color-scheme: dark)"
      scheme: slate
      primary: indigo
      accent: deep orange
      toggle:
        icon: material/weather-sunny
        name: Switch to the light palette

extra:
  generator: false      # no "Made with Material" link to another host

extra_css:
  - assets/katex/katex.min.css
  - assets/stylesheets/fourbar.css

extra_javascript:
  - assets/javascripts/scroll-cue.js
  - assets/javascripts/copy-code.js


plugins:
  # brackets and a full stop before a non-digit separate terms, so that "Eq. (22)" is "eq" and
  # "22"; an underscore does not ("k_1"). The hook rewrites the index (scripts/site/search_text.py).
  - search:
      separator: '[\s\-,:;!=\[\]()"/|]+|\.(?!\d)'
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            separate_signature: true
            show_signature_annotations: true
            heading_level: 2
            filters: ["!^_"]

markdown_extensions:
  - abbr
  - admonition
  - attr_list
  - def_list
  - footnotes
  - md_in_html
  - tables
  - toc:
      permalink: true
      toc_depth: 3
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.blocks.caption
  - pymdownx.details
  - pymdownx.highlight:
      pygments_lang_class: true
  - pymdownx.inlinehilite
  - pymdownx.superfences
  - pymdownx.tabbed:
      alternate_style: true
