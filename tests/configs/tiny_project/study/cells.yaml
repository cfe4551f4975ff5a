scenario: reference
outputs: cells
axes:
  vehicle.mass_kg: 250
