# What `snakemake -j2` rebuilds. Pick a profile with `--config profile=paper`, send the
# results elsewhere with `--config results=/some/folder`.
# Units: velocities in c, temperatures in T0 = m c^2 / k_B; every other setting in the units of
# its model (`diskimpact models` lists each model's knobs, defaults and units: model A radius
# in d0, time step in sqrt(m/kappa); model B time step in R/c).
# Each study lists model entries: {model: NAME, any scene field or knob: value}. A list value
# in an entry runs every value (figure 3's radii). The scene sheet (rules/common.smk) turns this
# into one row per impact; every record carries its study, knob and value as tags.
# Validated against schemas/config.schema.yaml before anything runs.
profile: quick
results: null          # null: the profile's own folder

profiles:
  quick:               # a few minutes on 2 cores: small disks, the paper's smaller mode set
    results: results/quick
    cor_vs_velocity:               # figure 1, T = 0
      velocities: [0.005, 0.02, 0.1, 0.2]
      models:                      # the first minus the last is the summary's difference
        - {model: A, radius: 6}
        - {model: B, modes: 437}
    force_vs_compression:          # figure 2, T = 0
      velocities: [0.01, 0.001]
      models:
        - {model: B, modes: 437}
    contact_time:                  # figure 3, T = 0; dt 4x the paper's: contact time within 5e-4 (results/bench/speed_accuracy_A)
      velocities: [0.01, 0.03, 0.1]
      models:
        - {model: A, radius: [5, 6, 8], dt: 6.4e-3}
    temperature_sweep:             # figures 4-6: samples differ only in their seed
      temperatures: [0.02, 0.05]
      velocities: [0.03, 0.06, 0.1, 0.15, 0.2]
      low_velocities: [0.005]
      samples: 3
      models:                      # `thermal`: settings of the T > 0 samples only (the T = 0 reference keeps the entry's)
        - {model: A, radius: 8, thermal: {dt: 3.2e-3}}
        - {model: B, modes: 437}
      deformed_example: {model: A, radius: 8, temperature: 0.05, velocity: 0.2, seed: 1}
    a_vs_b:                        # why figure 1's models differ: one knob at a time, T = 0
      velocities: [0.1]
      series:                      # `vary`: the knob this series changes, and its values
        - {model: A, vary: {radius: [5, 6, 8]}}
        - {model: A, radius: 6, vary: {wall_decay: [25, 100]}}       # a d0; the default is 100
        - {model: A, radius: 6, vary: {lattice_angle: [0, 30]}}      # degrees; 0: a bond along the wall
        - {model: B, modes: 437, dt: 1.25e-3, vary: {wall_decay: [500]}}   # a R; a stiffer wall needs a shorter step
        - {model: B, modes: 437}   # model B at its paper settings

  paper:               # the seed's settings
    results: results
    cor_vs_velocity:
      velocities: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25]
      models:
        - {model: A, radius: 20}
        - {model: B, modes: 437}
        - {model: B, modes: 1189}
    force_vs_compression:
      velocities: [0.01, 0.001]
      models:
        - {model: B, modes: 1189}
    contact_time:                  # dt 4x the paper's: contact time within 5e-4 (results/bench/speed_accuracy_A)
      velocities: [0.005, 0.01, 0.03, 0.1, 0.2]
      models:
        - {model: A, radius: [40, 60, 70, 80], dt: 6.4e-3}
    temperature_sweep:
      temperatures: [0.01, 0.02, 0.03, 0.04, 0.05]
      velocities: [0.03, 0.045, 0.06, 0.075, 0.09, 0.105, 0.12, 0.14, 0.16, 0.18, 0.2, 0.225, 0.25, 0.3]
      low_velocities: [0.002, 0.005, 0.01]
      samples: 10
      models:                      # thermal dt 2x the paper's: T = 0 COR within 3e-5; same sample means at T = 0.03
        - {model: A, radius: 20, thermal: {dt: 3.2e-3}}
        - {model: B, modes: 437}
      deformed_example: {model: A, radius: 20, temperature: 0.03, velocity: 0.22, seed: 1}   # the seed's figure 6(a)
    a_vs_b:
      velocities: [0.01, 0.1, 0.2]
      series:
        - {model: A, vary: {radius: [10, 20, 30, 40]}}
        - {model: A, radius: 20, vary: {wall_decay: [25, 100, 400]}}   # a R = 500 (model B's), 2000, 8000
        - {model: A, radius: 20, vary: {lattice_angle: [0, 15, 30]}}   # 30: a single site at the bottom
        - {model: B, modes: 1189, dt: 1.25e-3, vary: {wall_decay: [500, 2000]}}   # 2000: model A's a R at R = 20
        - {model: B, modes: 1189}
