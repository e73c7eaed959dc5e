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
      dt: 6.4e-3                   # 4x the paper's: contact time within 5e-4 (results/bench/speed_accuracy_A)
    temperature_sweep:             # figures 4-6: samples differ only in their seed
      model_a_radius: 8
      model_a_dt: 3.2e-3
      model_b_modes: 437
      temperatures: [0.02, 0.05]
      velocities: [0.03, 0.06, 0.1, 0.15, 0.2]
      low_velocities: [0.005]
      samples: 3
      deformed_example: {temperature: 0.05, velocity: 0.2, seed: 1}
    a_vs_b:                        # why figure 1's models differ: one knob at a time, T = 0
      velocities: [0.1]
      model_a_radii: [5, 8]
      model_a_wall_decays: [25]    # a d0; the default is 100
      model_a_lattice_angles: [30] # degrees; the default is 0 (a bond along the wall)
      model_b_modes: 437
      model_b_wall_decays: [500]   # a R
      model_b_dt: 1.25e-3          # R/c; a stiffer wall needs a shorter step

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
      dt: 6.4e-3                   # 4x the paper's: contact time within 5e-4 (results/bench/speed_accuracy_A)
    temperature_sweep:
      model_a_radius: 20
      model_a_dt: 3.2e-3           # 2x the paper's: T = 0 COR within 3e-5; same sample means at T = 0.03
      model_b_modes: 437
      temperatures: [0.01, 0.02, 0.03, 0.04, 0.05]
      velocities: [0.03, 0.045, 0.06, 0.075, 0.09, 0.105, 0.12, 0.14, 0.16, 0.18, 0.2, 0.225, 0.25, 0.3]
      low_velocities: [0.002, 0.005, 0.01]
      samples: 10
      deformed_example: {temperature: 0.03, velocity: 0.22, seed: 1}   # the seed's figure 6(a)
    a_vs_b:
      velocities: [0.01, 0.1, 0.2]
      model_a_radii: [10, 20, 30, 40]
      model_a_wall_decays: [25, 400]          # a R = 500 (model B's) and 8000 at R = 20
      model_a_lattice_angles: [15, 30]        # 30: a single site at the bottom
      model_b_modes: 1189
      model_b_wall_decays: [500, 2000]        # 2000: model A's a R at R = 20
      model_b_dt: 1.25e-3
