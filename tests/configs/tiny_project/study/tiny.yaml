description: Two masses
scenario: reference
batch_size: 1
axes:
  vehicle.mass_kg: 250, 290
