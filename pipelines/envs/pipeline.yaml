# The software of every rule, for `snakemake --use-conda`: the same pinned
# versions that CI builds the paper with (requirements.lock), installed by pip.
# Without --use-conda the rules run in the Python that runs Snakemake, which
# the README sets up from the same two files.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../requirements.txt
      - -c ../../requirements.lock
      - -e ../..             # the project itself: model/ and pipelines/
