# Table of contents (Jupyter Book 1, sphinx-external-toc format).
# Only the files listed here are built (only_build_toc_files in _config.yml).
format: jb-book
root: book/index
chapters:
  - file: book/quadratic_drag
  - file: book/integral_of_motion
  - file: book/limiting_cases
  - file: book/power_linear_drag
  - file: book/api
  - file: book/references
