# Table of contents of the course-book site (Jupyter Book 1, sphinx-external-toc).
# Only files listed here are built (`only_build_toc_files: true` in _config.yml).
format: jb-book
root: book/index
options:  # chapters numbered 1-6, sections 3.1...; equations and figures per chapter: (3.2)
  numbered: 2  # chapter and section numbers only: the exercise questions keep their own
chapters:
  - file: book/01-introduction/introduction
  - file: book/02-frames/frames
    sections:
      - file: book/02-frames/exercise
  - file: book/03-rotations/rotations
    sections:
      - file: book/03-rotations/exercise
  - file: book/04-transforms/transforms
    sections:
      - file: book/04-transforms/exercise
  - file: book/05-arm2r/arm2r
    sections:
      - file: book/05-arm2r/exercise
  - file: book/06-odometry/odometry
    sections:
      - file: book/06-odometry/exercise
