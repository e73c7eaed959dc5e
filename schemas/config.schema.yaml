$schema: "https://json-schema.org/draft/2020-12/schema"
description: diskimpact workflow configuration (config.yaml)
type: object
required: [profile, profiles]
additionalProperties: false
properties:
  profile:
    type: string
    description: name of the profile under `profiles` to run
  results:
    type: [string, "null"]
    description: output folder; null takes the profile's own
  calibration:
    $ref: "#/$defs/calibration"
  verification:
    type: object
    required: [fraction, seed, parts]
    additionalProperties: false
    properties:
      fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
      seed: {type: integer, minimum: 0, maximum: 2147483647}
      parts: {type: integer, minimum: 1, maximum: 64}
  profiles:
    type: object
    minProperties: 1
    additionalProperties:
      $ref: "#/$defs/profile"

$defs:
  velocity:
    description: v/c; the lower bound is diskimpact.scene.MIN_VELOCITY (slower contacts are all wall)
    type: number
    minimum: 1.0e-6
    exclusiveMaximum: 1
  seed:
    description: a seed of the initial internal motion (LAMMPS takes 1 .. 2^31 - 1)
    type: integer
    minimum: 1
    maximum: 2147483647
  dt:
    description: >
      a time step in the model's time unit; 1 is far past any step the calibration found
      stable (its ladders stop at 0.08 sqrt(m/kappa) for the lattices, 0.04 R/c for model B)
    type: number
    exclusiveMinimum: 0
    maximum: 1
  temperature:
    description: T/T0
    type: number
    minimum: 0
  velocities:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/velocity"}
  entry:
    type: object
    description: >
      one model of a study: {model: NAME, scene field or knob: value}; a list runs each value.
      The names and ranges of the knobs are the registry's (`diskimpact models`); the scene
      sheet checks every entry against it before anything runs.
    required: [model]
    properties:
      model: {type: string}
      vary:
        type: object
        description: the one knob this series changes, with its values
        minProperties: 1
        maxProperties: 1
        additionalProperties: {type: array, minItems: 1, uniqueItems: true}
      thermal:
        type: object
        description: settings of the T > 0 samples only (temperature_sweep)
        properties:
          dt: {$ref: "#/$defs/dt"}
          tolerance: {$ref: "#/$defs/tolerance"}
      temperatures:
        type: array
        description: this entry's temperatures instead of the sweep's (temperature_sweep)
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      tolerance: {$ref: "#/$defs/tolerance"}
      tan_angles:
        type: array
        description: this entry's tan(psi) instead of the study's (oblique)
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0, maximum: 1000}
      normal_velocity:
        description: this entry's normal speed series instead of the study's; null, none (oblique)
        oneOf: [{type: "null"}, {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}]
      velocity: {$ref: "#/$defs/velocity"}
      seed: {anyOf: [{$ref: "#/$defs/seed"}, {type: array, minItems: 1, uniqueItems: true, items: {$ref: "#/$defs/seed"}}]}
      dt: {anyOf: [{$ref: "#/$defs/dt"}, {type: array, minItems: 1, uniqueItems: true, items: {$ref: "#/$defs/dt"}}]}
      temperature: {$ref: "#/$defs/temperature"}
    additionalProperties:
      anyOf:
        - {type: [number, string]}
        - {type: array, minItems: 1, uniqueItems: true, items: {type: [number, string]}}
  tolerance:
    description: >
      the settings --tolerance chooses from the calibration table: a number (the COR's absolute
      error) or {measure: error} with measure cor, contact_time or max_force (relative errors), or
      {standard_error: F} at T > 0 (the step's bias at most F times the sample mean's standard error); null: the entry's own settings, no tolerance
    oneOf:
      - {type: "null"}
      - {type: number, exclusiveMinimum: 0, maximum: 1}
      - type: object
        minProperties: 1
        maxProperties: 1
        propertyNames: {enum: [cor, contact_time, max_force, standard_error]}
        additionalProperties: {type: number, exclusiveMinimum: 0, maximum: 1}
  ladder:
    type: object
    required: [knob, reference, values]
    additionalProperties: false
    properties:
      knob: {type: string}
      reference: {anyOf: [{type: [number, string]}, {type: object, minProperties: 1}]}
      values: {type: array, minItems: 1, uniqueItems: true, items: {type: [number, string]}}
      with: {type: object}
      tunable: {type: boolean}
      velocities: {$ref: "#/$defs/velocities"}
  calibration:
    type: object
    required: [bases]
    additionalProperties: false
    properties:
      table: {type: string, minLength: 1}   # default: diskimpact.paths.CALIBRATION_TABLE
      bases:
        type: array
        minItems: 1
        items:
          type: object
          required: [name, scene, velocities, ladders]
          additionalProperties: false
          properties:
            name: {type: string, pattern: "^[A-Za-z0-9_]+$"}
            scene:
              type: object
              required: [model]
            velocities: {$ref: "#/$defs/velocities"}
            ladders: {type: array, minItems: 1, items: {$ref: "#/$defs/ladder"}}
            thermal:
              type: object
              required: [temperatures, velocities, samples]
              additionalProperties: false
              properties:
                temperatures: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
                velocities: {$ref: "#/$defs/velocities"}
                samples: {type: integer, minimum: 2, maximum: 100}
                reference: {type: object}
                values: {type: object, additionalProperties: {type: array, minItems: 1}}
  entries:
    type: array
    minItems: 1
    items: {$ref: "#/$defs/entry"}
  profile:
    type: object
    required: [results, cor_vs_velocity, force_vs_compression, contact_time, temperature_sweep, static_contact, a_vs_b]
    additionalProperties: false
    properties:
      results: {type: string, minLength: 1}
      side_files:
        enum: [all, read]
        description: >
          which side files of the records (.npz, .final.data) the workflow asks for, so that a
          deleted one is made again: `all` (the default), or `read`, only those a table or figure
          reads (a profile whose other side files are not kept: the paper's, see .gitignore)
      cor_vs_velocity:
        type: object
        required: [velocities, models]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          models: {$ref: "#/$defs/entries"}
          tolerance: {$ref: "#/$defs/tolerance"}
      random_network:
        description: >
          beyond the paper (`snakemake -j2 extended`, not part of the profile's own run): figure 10,
          COR against v at T = 0 of the random isotropic network disk (lattice random), averaged over
          the entries' network seeds, beside model B with the network's own Poisson ratio
        type: object
        required: [velocities, models]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          models: {$ref: "#/$defs/entries"}
          tolerance: {$ref: "#/$defs/tolerance"}
      force_vs_compression:
        type: object
        required: [velocities, models]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          models: {$ref: "#/$defs/entries"}
          tolerance: {$ref: "#/$defs/tolerance"}
      contact_time:
        type: object
        required: [velocities, models]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          models: {$ref: "#/$defs/entries"}
          tolerance: {$ref: "#/$defs/tolerance"}
      temperature_sweep:
        type: object
        required: [temperatures, velocities, low_velocities, samples, models, deformed_example]
        additionalProperties: false
        properties:
          temperatures:
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          velocities: {$ref: "#/$defs/velocities"}
          low_velocities: {$ref: "#/$defs/velocities"}
          samples: {type: integer, minimum: 2, maximum: 1000}
          samples_per_job: {type: integer, minimum: 1, maximum: 1000}   # a point's samples in jobs of at most this many (default: one job)
          models: {$ref: "#/$defs/entries"}
          tolerance: {$ref: "#/$defs/tolerance"}
          deformed_example:
            allOf:
              - {$ref: "#/$defs/entry"}
              - {required: [model, temperature, velocity, seed]}
      oblique:
        description: >
          beyond the paper (`snakemake -j2 extended`): figure 12, the normal COR, beta and the spin
          against tan(psi) at the speed |v| = velocity, each oblique impact beside the head-on one at
          its normal speed |v| cos(psi); and, with normal_velocity, a second series at that normal
          speed (|v| = v_n / cos(psi)). An entry may give its own tan_angles, and normal_velocity
          (null: no such series for it)
        type: object
        required: [velocity, tan_angles, models]
        additionalProperties: false
        properties:
          velocity: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          normal_velocity: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          tan_angles:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0, maximum: 1000}
          models: {$ref: "#/$defs/entries"}
          tolerance: {$ref: "#/$defs/tolerance"}
      smooth_static:
        description: >
          beyond the paper (`snakemake -j2 extended`): figure 11, the static contact law of disks with
          a smooth rim, a random network (lattice random, each network_seed) or the triangular lattice
          with a circular rim (model L, rim_gap circle); each entry's list values run every value
        type: object
        required: [loads, models]
        additionalProperties: false
        properties:
          loads:
            type: array
            description: F/(Y R) first, last and count, log-spaced
            minItems: 3
            maxItems: 3
            prefixItems:
              - {type: number, exclusiveMinimum: 0, maximum: 0.1}
              - {type: number, exclusiveMinimum: 0, maximum: 0.1}
              - {type: integer, minimum: 1, maximum: 100}
          models:
            type: array
            minItems: 1
            items:
              type: object
              required: [model, radius]
              additionalProperties: false
              properties:
                model: {enum: [A, L]}
                radius:
                  type: array
                  minItems: 1
                  uniqueItems: true
                  items: {type: integer, minimum: 3, maximum: 400}
                lattice: {enum: [triangular, random]}
                network_seed:
                  type: array
                  minItems: 1
                  uniqueItems: true
                  items: {type: integer, minimum: 1, maximum: 2147483647}
                rim_gap: {enum: [sites, circle]}
      static_contact:
        type: object
        required: [loads, models]
        additionalProperties: false
        properties:
          loads:
            type: array
            description: F/(Y R) first, last and count, log-spaced
            minItems: 3
            maxItems: 3
            prefixItems:
              - {type: number, exclusiveMinimum: 0, maximum: 0.1}
              - {type: number, exclusiveMinimum: 0, maximum: 0.1}
              - {type: integer, minimum: 1, maximum: 100}
          models:
            type: array
            minItems: 1
            items:
              type: object
              required: [model, radius]
              additionalProperties: false
              properties:
                model: {enum: [A, L]}
                radius:
                  type: array
                  minItems: 1
                  uniqueItems: true
                  items: {type: integer, minimum: 3, maximum: 400}
      trajectories:
        type: object
        description: >
          impacts that write a trajectory (a dump OVITO and MDAnalysis read), each with its
          strain table and a movie; `every`: steps between frames, a multiple of 20
        required: [every, scenes]
        additionalProperties: false
        properties:
          every: {type: integer, minimum: 20, maximum: 1000000}
          scenes:
            type: array
            minItems: 1
            items:
              allOf:
                - {$ref: "#/$defs/entry"}
                - {required: [model, velocity]}
      a_vs_b:
        type: object
        required: [velocities, series]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          series: {$ref: "#/$defs/entries"}
          tolerance: {$ref: "#/$defs/tolerance"}
