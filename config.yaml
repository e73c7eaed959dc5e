# What `snakemake -j2` rebuilds. Pick a profile with `--config profile=paper`.
# Velocities in c, temperatures in T0 = m c^2 / k_B, radii in d0.
profile: quick

profiles:
  quick:          # a couple of minutes on 2 cores: small disk, few velocities
    results: results/quick
    model_a:
      radius: 8
      velocities: [0.003, 0.01, 0.03, 0.1, 0.2]
  paper:          # the seed's settings
    results: results
    model_a:
      radius: 20
      velocities: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2]
