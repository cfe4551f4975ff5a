# The reproducibility check: `python -m pipelines.repro check` rebuilds the
# whole paper from a clean results/ in a scratch folder and compares it with
# the committed report/ (see pipelines/repro/check.py and the README).
baseline: report          # the reference: the committed report/ and its manifest.json
build: .repro/build       # scratch work folder for the clean rebuild (git-ignored)
diff: .repro/diff         # where a failed check writes its summary and difference images

# Files of report/ that differ from build to build by design: provenance.md
# names the commit that built the results.
skip: [provenance.md]

# When bytes differ, the data decide how much moved. In the baseline's own
# environment (Python, core packages, CPU: report/manifest.json) any
# difference in bytes fails; in another, a figure or table passes if its data
# agree within these tolerances (|new - baseline| <= abs + rel * |baseline|).
tolerance:
  figure_data: {rel: 1.0e-6, abs: 1.0e-9}    # the plotted series, figures/data/*.csv
  table_cells: {rel: 1.0e-6, abs: 1.0e-12}   # numbers as printed in tables/*.csv

max_listed: 8             # moved cells or series listed per file (the count is always given)

# The studies (and decisions, conf/decision/) the baseline covers: README.md has a section for each, the manifest their
# files. A study of conf/study/ not listed (a user's own) is built and reported all the same,
# in report/user_studies.md, and the check lists its files as not in the baseline without
# failing. Change on purpose: python -m pipelines.repro accept --add <study> (or --remove).
baseline_studies: [reference, gear_ratio, vehicle_mass, battery_config, sensitivity_vehicle, acceleration_surfaces, gear_acceleration, gear_hill_climb, gear_endurance, gear_operating_points, gear, balancing_rest, balancing_to_cutoff, thermal_pack_size, soc_estimation, soc_estimation_trace, gear_acceleration_tc, gear_hill_climb_tc, gear_endurance_tc, gear_tc, track_lap, track_gear_lap, track_gear_endurance, track_mass_endurance, track_modules_endurance, track_pace_endurance]

# numpy's SIMD kernels every job of the workflow runs without (NPY_DISABLE_CPU_FEATURES, set by the
# Snakefile; pipelines/core/numerics.py): AVX-512's, which round the last bit otherwise than AVX2's and
# move the cell fits' parameters in their 6th digit. Without them, under numpy 2.4 (the lock's), a Zen 5
# builds the fits and validation of a Zen 3 byte for byte. numpy 2.4's names first, then the AVX-512
# targets numpy 2.0 to 2.3 dispatch (measured only under 2.4); each call keeps the names its numpy
# dispatches on the machine and leaves out the rest (another version's, another architecture's).
numpy_disabled_simd: [X86_V4, AVX512_ICL, AVX512_SPR, AVX512F, AVX512CD, AVX512_KNL, AVX512_KNM, AVX512_SKX, AVX512_CLX, AVX512_CNL]
