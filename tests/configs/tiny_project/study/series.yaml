scenario: reference
outputs: timeseries
timeseries_dt_s: 1.0
axes:
  vehicle.mass_kg: 250
