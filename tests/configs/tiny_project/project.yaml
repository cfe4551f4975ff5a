# The tiny project of tests/workflow/test_pipeline.py (README.md here): the reference run cut to this.
duration_s: 60.0
