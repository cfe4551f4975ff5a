# The SOC error against time behind panel (d) of report/figures/study_soc_estimation.errors.png:
# scenario soc_estimation_4h (automotive sensors, a current offset of 1 % of
# 1C) with the estimators started at the truth and 0.2 below it. Timeseries
# written every 10 s (about 0.5 MB a point).
description: "SOC estimation at a current offset of 1 % of 1C, started at the truth and 0.2 below (4 h)"
scenario: soc_estimation_4h
outputs: timeseries
timeseries_dt_s: 10.0
axes:
  battery.estimator.soc_initial: 1.0, 0.8
extra_figures: [soc_error]  # the error against time, beside the summary's figure
figure_columns: [soc_error_rms_cc, soc_error_rms_ekf, soc_error_max_cc, soc_error_max_ekf]
table_columns: [soc_error_rms_cc, soc_error_max_cc, soc_error_final_cc, soc_error_rms_ekf, soc_error_max_ekf, soc_error_final_ekf]
