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
  quick:               # 68 jobs, about 75 s on 2 cores: small disks, the paper's smaller mode set, two samples a point
    results: results/quick
    cor_vs_velocity:               # figure 1, T = 0
      velocities: [0.01, 0.1, 0.2]
      models:                      # the first minus the last is the summary's difference
        - {model: A, radius: 6}
        - {model: L, radius: 6, dt: 3.2e-3}   # model A's network with linearised springs (2x A's step: < 1e-5 in the COR)
        - {model: B, modes: 437, tolerance: 1.0e-5}   # its time step from results/calibration
    random_network:                # figure 10, beyond the paper (`snakemake -j2 extended`): the random network disk
      velocities: [0.01, 0.1]
      models:
        - {model: A, radius: 6, lattice: random, network_seed: [1, 2]}
        - {model: L, radius: 6, lattice: random, network_seed: [1, 2], dt: 3.2e-3}
        - {model: B, modes: 437, poisson_ratio: 0.2886}   # the continuum with the network's sigma (network.disks.RANDOM)
    oblique:                       # figure 12, beyond the paper (`snakemake -j2 extended`): oblique impacts on a block
      velocity: 0.1                # |v|, c; each oblique impact also runs head-on at |v| cos(psi)
      normal_velocity: 0.05        # and at this normal speed (the block only)
      tan_angles: [0, 1, 3]
      models:
        - {model: A, radius: 4, dt: 6.4e-3, target: block, target_width: 20, target_thickness: 12}
        - {model: A, radius: 4, dt: 6.4e-3, target: held_block, target_width: 20, target_thickness: 12, normal_velocity: null}
    smooth_static:                 # figure 11, beyond the paper (`snakemake -j2 extended`): the static law on smooth rims
      loads: [1.0e-4, 1.0e-2, 4]
      models:
        - {model: A, radius: [8], lattice: random, network_seed: [1]}
        - {model: L, radius: [8], lattice: random, network_seed: [1, 2]}
        - {model: L, radius: [8], rim_gap: circle}      # the triangular lattice with a circular rim
    force_vs_compression:          # figure 2, T = 0
      velocities: [0.01, 0.003]
      models:
        - {model: B, modes: 437}
    contact_time:                  # figure 3, T = 0; dt 4x the paper's: contact time within 5e-4 (results/bench/speed_accuracy_A)
      velocities: [0.01, 0.1]
      models:
        - {model: A, radius: [5, 8], dt: 6.4e-3}
    temperature_sweep:             # figures 4-6: samples differ only in their seed
      temperatures: [0.02, 0.05]   # model A's v_cr at two temperatures (its linear law); L and B at one
      velocities: [0.05, 0.1, 0.2]
      low_velocities: [0.05]       # the COR > 1 census: the lowest of the grid
      samples: 2
      models:                      # `thermal`: settings of the T > 0 samples only (the T = 0 reference keeps the entry's)
        - {model: A, radius: 8, thermal: {dt: 3.2e-3}}
        - {model: L, radius: 8, dt: 3.2e-3, temperatures: [0.05]}   # linear springs: no plastic drop expected
        - {model: B, modes: 437, temperatures: [0.05]}
      deformed_example: {model: A, radius: 6, temperature: 0.05, velocity: 0.2, seed: 1}
    static_contact:                # figure 2's static law: the disk pressed onto the wall by a body force
      loads: [1.0e-4, 1.0e-2, 4]   # F/(Y R): first, last, count (log-spaced)
      models:
        - {model: A, radius: [8]}            # LAMMPS minimize (lammps_inputs/static_A.lmp)
        - {model: L, radius: [8, 16]}        # Newton on the linearised network
    a_vs_b:                        # why figure 1's models differ: one knob at a time, T = 0
      velocities: [0.1]
      series:                      # `vary`: the knob this series changes, and its values
        - {model: A, vary: {radius: [5, 8]}}
        - {model: A, radius: 6, vary: {wall_decay: [25]}}            # a d0; the default is 100
        - {model: A, radius: 6, vary: {lattice_angle: [30]}}         # degrees; the default 0: a bond along the wall
        - {model: B, modes: 437, dt: 1.25e-3, vary: {wall_decay: [500]}}   # a R; a stiffer wall needs a shorter step
        - {model: B, modes: 437}   # model B at its paper settings
        - {model: L, dt: 3.2e-3, vary: {radius: [5, 8]}}   # model A's network, linearised springs
    trajectories:                  # watch an impact: its dump (OVITO, MDAnalysis), strain table and movie
      every: 4000                  # steps between frames (a multiple of 20): 14 frames
      scenes:
        - {model: A, radius: 6, temperature: 0.05, velocity: 0.2, seed: 1}   # figure 6's scene

  paper:               # the seed's settings; time steps chosen by --tolerance from results/calibration
    results: results
    side_files: read               # only the .npz and .final.data a figure reads are kept (.gitignore): 0.5 GB otherwise
    cor_vs_velocity:
      tolerance: 1.0e-4            # figure 1 quotes CORs to 4 digits
      velocities: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25]
      models:
        - {model: A, radius: 20}
        - {model: L, radius: 20, dt: 3.2e-3, tolerance: null}   # A's network, linearised springs (not calibrated; 2x the paper's step moves its COR by < 1e-5)
        - {model: B, modes: 437, tolerance: 1.0e-5}    # claims 1-2 quote 1e-4 differences between B's curves
        - {model: B, modes: 1189, tolerance: 1.0e-5}
    random_network:                # figure 10, beyond the paper (`snakemake -j2 extended`): T = 0, five networks
      velocities: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.25]
      models:                      # the paper's step (no calibration covers lattice random yet); L at twice it, as in figure 1
        - {model: A, radius: 20, lattice: random, network_seed: [1, 2, 3, 4, 5]}
        - {model: L, radius: 20, lattice: random, network_seed: [1, 2, 3, 4, 5], dt: 3.2e-3}
        - {model: B, modes: 1189, poisson_ratio: 0.2886}   # the network's sigma (its box holds 1125 modes); the paper's step
    oblique:                       # figure 12, beyond the paper (`snakemake -j2 extended`): oblique impacts on a block
      velocity: 0.1                # |v|, c (Kuninaka and Hayakawa's); each also runs head-on at |v| cos(psi)
      normal_velocity: 0.05        # and a second series at this normal speed, |v| = v_n / cos(psi)
      tan_angles: [0, 0.5, 1, 2, 3, 4, 5, 6, 7, 8, 10]   # tan 10 starts 77 d0 upstream (R = 4): a block 45R wide holds it (docs/models.md)
      models:                      # 45R x 12R: no wave back under the disk before a 0.1c head-on contact ends (docs/models.md)
        - {model: A, radius: 4, dt: 6.4e-3, target: block, target_width: 45, target_thickness: 12, target_stiffness: [0.5, 2.0]}
        - {model: A, radius: 4, dt: 6.4e-3, target: held_block, target_width: 45, target_thickness: 12, normal_velocity: null,
           tan_angles: [0, 0.5, 1, 2, 3, 5, 10]}
        - {model: A, radius: 4, dt: 6.4e-3, target: block, target_lattice: random, target_seed: [1, 2, 3, 4, 5],   # five networks: the spread
           target_width: 20, target_thickness: 12, target_stiffness: 2.0, tan_angles: [0, 1, 2, 3], normal_velocity: null}
    smooth_static:                 # figure 11, beyond the paper (`snakemake -j2 extended`): the static law on smooth rims
      loads: [1.0e-4, 1.0e-2, 9]   # figure 2's
      models:
        - {model: A, radius: [40, 80], lattice: random, network_seed: [1, 2, 3]}
        - {model: L, radius: [40, 80, 160], lattice: random, network_seed: [1, 2, 3]}
        - {model: L, radius: [40, 80, 160], rim_gap: circle}   # the triangular lattice with a circular rim
    force_vs_compression:          # the paper's settings: two cheap runs whose whole series is the figure
      velocities: [0.01, 0.001]
      models:
        - {model: B, modes: 1189}
    contact_time:
      tolerance: {contact_time: 5.0e-3}   # figure 3: 0.5 %, 3x under the fit's +-1.6 % and the 5-15 % misses; at R = 40 the lattice's
                                          # contact time itself moves by 0.05-0.15 % between dt and dt/2 (calibration A_R40)
      velocities: [0.005, 0.01, 0.03, 0.1, 0.2]
      models:
        - {model: A, radius: [40, 60, 70, 80]}
    temperature_sweep:
      tolerance: 1.0e-3            # sweeps: well under the sample spread (standard errors about 1e-2)
      temperatures: [0.01, 0.02, 0.03, 0.04, 0.05]
      velocities: [0.03, 0.045, 0.06, 0.075, 0.09, 0.105, 0.12, 0.14, 0.16, 0.18, 0.2, 0.225, 0.25, 0.3]
      low_velocities: [0.002, 0.005, 0.01]
      samples: 10
      samples_per_job: 5           # two jobs a point: none runs for more than 3 min (0.002c, T = 0.05: 229 s in one)
      models:
        - {model: A, radius: 20, thermal: {dt: 3.2e-3, tolerance: null}}   # see below
        - {model: L, radius: 20, temperatures: [0.03, 0.05]}   # A's network, linear springs: can it lose the COR without plasticity?
        - {model: B, modes: 437, tolerance: 1.0e-4}    # claim 11 quotes B's changes of 4e-4 to 9e-4
      # Model A's T > 0 samples keep twice the paper's step: the hot disk is chaotic, so the
      # calibration bounds the step's bias of a sample mean statistically (3 samples a point),
      # and at 1e-3 that bound admits no larger step (results/calibration, tolerance.bias_bound;
      # at 0.002c, T = 0.03 the bias is resolved: 31 +- 15 dt^2, 3e-4 at this step). Next (issue
      # 20): `thermal: {tolerance: {standard_error: 0.25}}` for A and L, the step's bias bound at
      # most a quarter of each point's standard error, once the calibration is redone.
      deformed_example: {model: A, radius: 20, temperature: 0.03, velocity: 0.22, seed: 1, tolerance: null}   # the seed's figure 6(a), at the paper's step: a hot disk is chaotic, another step is another disk
    static_contact:                # figure 2's static law, against the seed's 2D Hertz law and Gerl-Zippelius'
      loads: [1.0e-4, 1.0e-2, 9]   # F/(Y R): first, last, count (log-spaced)
      models:
        - {model: A, radius: [40, 80]}
        - {model: L, radius: [40, 80, 160]}  # R = 160: 92k sites, its nine loads in 31 s (one factorisation)
    a_vs_b:
      tolerance: 1.0e-4            # the knob effects quoted are 1e-3 and more
      velocities: [0.01, 0.1, 0.2]
      series:
        - {model: A, vary: {radius: [10, 20, 30, 40]}}
        - {model: A, radius: 20, vary: {wall_decay: [25, 100, 400]}}   # a R = 500 (model B's), 2000, 8000
        - {model: A, radius: 20, vary: {lattice_angle: [0, 15, 30]}}   # 30: a single site at the bottom
        - {model: B, modes: 1189, dt: 1.25e-3, tolerance: null, vary: {wall_decay: [500, 2000]}}   # 2000: model A's a R at R = 20; a stiffer wall needs a shorter step
        - {model: B, modes: 1189}
        - {model: L, dt: 3.2e-3, tolerance: null, vary: {radius: [10, 20, 30, 40]}}   # A - B = (A - L) + (L - B) against 1/R
    trajectories:                  # watch an impact: its dump (OVITO, MDAnalysis), strain table and movie
      every: 1000                  # steps between frames: 1.6 sqrt(m/kappa), 80 frames over the contact
      scenes:
        - {model: A, radius: 20, velocity: 0.1}   # T = 0 at the paper's step
        # Kuninaka and Hayakawa's movies: 0.1c at tan psi = 2 and 10 onto figure 12's softer block (its own interval: 80 frames each)
        - {model: A, radius: 4, dt: 6.4e-3, velocity: 0.1, angle: 63.43494882292201, target: block, target_width: 45, target_thickness: 12, target_stiffness: 0.5, every: 1000}
        - {model: A, radius: 4, dt: 6.4e-3, velocity: 0.1, angle: 84.28940686250037, target: block, target_width: 45, target_thickness: 12, target_stiffness: 0.5, every: 2000}

# `snakemake -j2 verify`: rerun this share of a profile's records (drawn with this seed among
# those whose settings --tolerance chose) at the paper's settings, in `parts` parallel jobs.
verification: {fraction: 0.05, seed: 1, parts: 2}

# Speed against accuracy, the table `--tolerance` chooses from: `snakemake -j2 calibrate`.
# Each base is a model with its fixed settings; each ladder varies one knob through `values`
# (with the settings in `with`) and compares every run with `reference` (the knob's converged
# value, or settings). `tunable`: --tolerance may pick from it (a knob that names a curve, such
# as model B's mode count, is measured, never chosen). At T > 0 only tunable ladders run, as
# `samples` seeds against the thermal reference (the hot disk is chaotic: sample means compare).
# --tolerance promises twice the calibrated error (diskimpact.tolerance.DEFAULT_SAFETY).
calibration:                    # table: where it is written (default results/calibration/calibration.csv)
  bases:
    - name: A_R20
      scene: {model: A, radius: 20}
      velocities: [0.001, 0.002, 0.005, 0.01, 0.03, 0.1, 0.2, 0.3]
      thermal:
        temperatures: [0.03, 0.05]
        velocities: [0.002, 0.03, 0.1, 0.3]
        samples: 3
        reference: {dt: 3.2e-3}          # twice the paper's step (the paper profile's T > 0 runs until now)
        values: {dt: [6.4e-3, 1.28e-2, 1.92e-2, 2.56e-2, 3.2e-2, 3.84e-2, 5.12e-2]}
      ladders:
        - knob: dt                        # sqrt(m/kappa); the paper: 1.6e-3
          reference: 8.0e-4
          values: [1.6e-3, 3.2e-3, 6.4e-3, 1.28e-2, 1.92e-2, 2.56e-2, 3.2e-2, 3.84e-2, 4.48e-2, 5.12e-2, 6.4e-2, 8.0e-2]
          tunable: true
        - knob: table_points              # the linear wall table against the exact exponential
          with: {dt: 2.56e-2}
          reference: {wall_form: lepton}
          values: [501, 2001, 8001]
          velocities: [0.01, 0.1, 0.3]
    - name: A_random_R20                  # the random network disk (lattice random): any network_seed, R >= 20
      scene: {model: A, radius: 20, lattice: random, network_seed: 1}
      velocities: [0.002, 0.01, 0.05, 0.1]
      ladders:
        - knob: dt
          reference: 8.0e-4
          values: [1.6e-3, 3.2e-3, 6.4e-3, 1.28e-2, 2.56e-2, 5.12e-2, 8.0e-2]
          tunable: true
    - name: A_block_R4                    # model A on a target block (issue 22): any block size, seed and angle (at its normal speed), k_w/k_d <= 2
      scene: {model: A, radius: 4, target: block, target_stiffness: 2.0}
      velocities: [0.01, 0.03, 0.1, 0.2]
      ladders:
        - knob: dt                        # the soft interface (a = 3/d0): 16x the paper's step is within 1e-7 of the COR
          reference: 8.0e-4
          values: [1.6e-3, 3.2e-3, 6.4e-3, 1.28e-2, 2.56e-2, 5.12e-2, 8.0e-2]
          tunable: true
    - name: A_R40                         # figure 3's disks: the contact time at R = 40 (R = 20's does not carry over)
      scene: {model: A, radius: 40}
      velocities: [0.005, 0.01, 0.03, 0.1, 0.2]
      ladders:
        - knob: dt
          reference: 1.6e-3               # the paper's step: its own contact-time error is ~1e-6 at R = 20
          values: [3.2e-3, 6.4e-3, 1.28e-2, 1.92e-2, 2.56e-2, 3.84e-2]
          tunable: true
    - name: L_R20                         # model L (A's network, linearised springs): its T > 0 sweep
      scene: {model: L, radius: 20}
      velocities: [0.002, 0.005, 0.01, 0.03, 0.1, 0.2, 0.3]
      thermal:
        temperatures: [0.03, 0.05]
        velocities: [0.002, 0.03, 0.1, 0.3]
        samples: 3
        reference: {dt: 3.2e-3}
        values: {dt: [6.4e-3, 1.28e-2, 1.92e-2, 2.56e-2, 3.2e-2, 3.84e-2, 5.12e-2]}
      ladders:
        - knob: dt                        # sqrt(m/kappa), as model A's
          reference: 8.0e-4
          values: [1.6e-3, 3.2e-3, 6.4e-3, 1.28e-2, 1.92e-2, 2.56e-2, 3.2e-2, 3.84e-2, 4.48e-2, 5.12e-2, 6.4e-2, 8.0e-2]
          tunable: true
    - name: B_437
      scene: {model: B, modes: 437}
      velocities: [0.001, 0.002, 0.005, 0.01, 0.03, 0.1, 0.2, 0.3]
      thermal:
        temperatures: [0.03, 0.05]
        velocities: [0.002, 0.03, 0.1, 0.3]
        samples: 4
        reference: {dt: 1.25e-3, integrator: yoshida4}
      ladders:
        - knob: dt                        # R/c; the paper: 5e-3, Yoshida's fourth-order scheme
          reference: 3.125e-4
          values: [1.25e-3, 2.5e-3, 5.0e-3, 7.5e-3, 1.0e-2, 1.5e-2, 2.0e-2, 3.0e-2, 4.0e-2]
          tunable: true
        - knob: dt
          with: {integrator: strang}      # second order, a third of the wall evaluations a step
          reference: {integrator: yoshida4, dt: 3.125e-4}
          values: [1.25e-3, 2.5e-3, 5.0e-3, 7.5e-3, 1.0e-2, 1.5e-2, 2.0e-2, 3.0e-2]
          tunable: true
        - knob: dt
          with: {integrator: rk4}         # the non-symplectic baseline
          reference: {integrator: yoshida4, dt: 3.125e-4}
          values: [1.25e-3, 2.5e-3, 5.0e-3, 7.5e-3, 1.0e-2, 1.5e-2, 2.0e-2]
          tunable: true
        - knob: quadrature_spacing        # rad; the default at 437 modes: 4.5e-3
          reference: 1.1e-3
          values: [2.2e-3, 4.5e-3, 9.0e-3, 1.8e-2]
          velocities: [0.01, 0.1, 0.3]
        - knob: modes                     # against the paper's larger set
          reference: 1189
          values: [100, 200, 437]
          velocities: [0.01, 0.1, 0.3]
    - name: B_1189
      scene: {model: B, modes: 1189}
      velocities: [0.001, 0.002, 0.005, 0.01, 0.03, 0.1, 0.2, 0.3]
      ladders:
        - knob: dt
          reference: 6.25e-4
          values: [1.25e-3, 2.5e-3, 5.0e-3, 7.5e-3, 1.0e-2, 1.5e-2, 2.0e-2]
          tunable: true
        - knob: dt
          with: {integrator: strang}
          reference: {integrator: yoshida4, dt: 6.25e-4}
          values: [1.25e-3, 2.5e-3, 5.0e-3, 7.5e-3, 1.0e-2, 1.5e-2]
          tunable: true
