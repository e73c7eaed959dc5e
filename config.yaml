# What `snakemake -j2` rebuilds. Pick a profile with `--config profile=paper`, send the
# results elsewhere with `--config results=/some/folder`.
# Units: velocities in c, temperatures in T0 = m c^2 / k_B, radii in d0 (model A).
# Validated against schemas/config.schema.yaml before anything runs.
profile: quick
results: null          # null: the profile's own folder

profiles:
  quick:               # a few minutes on 2 cores: small disks, the paper's smaller mode set
    results: results/quick
    cor_vs_velocity:               # figure 1, T = 0
      velocities: [0.005, 0.02, 0.1, 0.2]
      model_a_radius: 6
      model_b_modes: [437]
    force_vs_compression:          # figure 2, model B, T = 0
      velocities: [0.01, 0.001]
      model_b_modes: 437
    contact_time:                  # figure 3, model A, T = 0
      radii: [5, 6, 8]
      velocities: [0.01, 0.03, 0.1]
    temperature_sweep:             # figures 4-6: samples differ only in their seed
      model_a_radius: 8
      model_b_modes: 437
      temperatures: [0.02, 0.05]
      velocities: [0.03, 0.06, 0.1, 0.15, 0.2]
      low_velocities: [0.005]
      samples: 3
      deformed_example: {temperature: 0.05, velocity: 0.2, seed: 1}

  paper:               # the seed's settings
    results: results
    cor_vs_velocity:
      velocities: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25]
      model_a_radius: 20
      model_b_modes: [437, 1189]
    force_vs_compression:
      velocities: [0.01, 0.001]
      model_b_modes: 1189
    contact_time:
      radii: [40, 60, 70, 80]
      velocities: [0.005, 0.01, 0.03, 0.1, 0.2]
    temperature_sweep:
      model_a_radius: 20
      model_b_modes: 437
      temperatures: [0.01, 0.02, 0.03, 0.04, 0.05]
      velocities: [0.03, 0.045, 0.06, 0.075, 0.09, 0.105, 0.12, 0.14, 0.16, 0.18, 0.2, 0.225, 0.25, 0.3]
      low_velocities: [0.002, 0.005, 0.01]
      samples: 10
      deformed_example: {temperature: 0.03, velocity: 0.22, seed: 1}   # the seed's figure 6(a)
