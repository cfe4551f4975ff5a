scenario: reference
outputs: summary
axes:
  vehicle.mass_kg: 250
