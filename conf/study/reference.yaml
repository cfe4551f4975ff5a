# The paper's reference run (Sec. VIII, Fig. 1 to 7): the base configuration, no axes.
description: "Reference run of the paper: 1000 s, base configuration (Fig. 1 to 7)"
scenario: reference
axes: {}
outputs: timeseries     # Fig. 1 to 7 draw its timeseries; paper_tables reads its config.yaml
