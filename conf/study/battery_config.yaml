# Paper Table 6: 4, 5 or 6 modules of 4S16P in series, 80 Ah throughout. The
# paper estimates range with Eq. (15); we also drive each pack to cut-off.
description: "Battery configuration: modules in series at 80 Ah (paper Table 6)"
scenario: to_cutoff
mode: product
axes:
  battery.modules_in_series: 4, 5, 6
