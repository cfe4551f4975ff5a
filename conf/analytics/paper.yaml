# Range estimators, Eq. (15) and (17).
range_full_km: 95.0     # R_full of the paper's linear estimator (Fig. 4 starts at 95.00 km) ...
range_full_pack_kwh: 5.76   # ... for its pack, 72.0 V x 80 Ah (Table 6, A): another pack's R_full scales with
                            # its rated energy (battery.nominal_energy_kwh), as Table 6 scales it
range_warmup_s: 30.0    # Eq. (17) is only started after a warm-up ...
range_warmup_km: 0.1    # ... and some distance, to avoid dividing by ~0
moved_distance_min_m: 0.01  # a run that travels less than 1 cm did not move: no Wh/km
